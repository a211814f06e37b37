#!/usr/bin/env bash
# DQN against Double-DQN on the same seeds (the paper's motivation): trains and evaluates the plain DQN
# target (Eq. 6) with scripts/run.sh, then compares it with a Double-DQN run of scripts/run.sh.
# usage: scripts/compare_targets.sh DOUBLE_DQN_RUN_NAME [--seeds "1 2 3"] [--model NAME|FILE]
#   DOUBLE_DQN_RUN_NAME: an existing results/<name> made by scripts/run.sh; the DQN run goes to
#   results/<name>_dqn and the comparison to results/<name>_dqn/comparison.md. --model: the physics model the
#   Double-DQN run used (scripts/run.sh --model), for the DQN run as well.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NAME="${1:?usage: compare_targets.sh DOUBLE_DQN_RUN_NAME [--seeds \"1 2 3\"]}"
shift
SEEDS="1 2 3"
MODEL_ARGS=()
while (($#)); do
  case "$1" in
    --seeds) SEEDS="$2"; shift 2 ;;
    --model) MODEL_ARGS=(--model "$2"); shift 2 ;;
    *) echo "compare_targets.sh: unknown argument '$1' (expected --seeds or --model)" >&2; exit 2 ;;
  esac
done
[[ -d "$REPO/results/$NAME" ]] || { echo "compare_targets.sh: no run results/$NAME (make it with scripts/run.sh --run $NAME)" >&2; exit 2; }
"$REPO/scripts/run.sh" --skip-setup --target dqn --no-baselines --seeds "$SEEDS" "${MODEL_ARGS[@]}" --run "${NAME}_dqn"
/usr/bin/python3 "$REPO/scripts/compare_targets.py" --double "$REPO/results/$NAME" --dqn "$REPO/results/${NAME}_dqn" \
  --out-md "$REPO/results/${NAME}_dqn/comparison.md"
