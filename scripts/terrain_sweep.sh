#!/usr/bin/env bash
# The terrain sweep: a policy (default the shipped models/best.pt) and the heuristic on every cell of the
# grid of config/sweep.yaml, 50 episodes per cell, the same starts and goals for both, on every core; then
# the table and the heat maps (scripts/plot_sweep.py).
#
# usage: scripts/terrain_sweep.sh [--checkpoint FILE] [--sweep FILE] [--episodes N] [--random] [--model NAME|FILE]
#                                 [--overrides FILE] [--training-ranges FILE] [--out DIR] [--skip-setup]
#   --random adds the random policy; --out defaults to results/sweep_<date>; --overrides (repeatable) merges run
#   sections over the config, e.g. task: {observation: history} for a policy trained on that observation;
#   --training-ranges FILE (the policy's terrain randomisation, e.g. config/randomised.yaml) hatches the held-out
#   cells and counts the targets on them apart.
# Writes DIR/sweep.csv, DIR/sweep_config.yaml (the values in effect), DIR/sweep.md, DIR/sweep_success.png
# and DIR/sweep_steps.png.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ARGS=(--policy checkpoint --policy heuristic)
OUT="$REPO/results/sweep_$(date +%Y%m%d-%H%M%S)"
SKIP_SETUP=0
PLOT_ARGS=()
while (($#)); do
  case "$1" in
    --checkpoint|--sweep|--episodes|--model|--overrides) ARGS+=("$1" "$2"); shift 2 ;;
    --random) ARGS+=(--policy random); shift ;;
    --training-ranges) PLOT_ARGS+=(--training-ranges "$2"); shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --skip-setup) SKIP_SETUP=1; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "terrain_sweep.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [[ $SKIP_SETUP -eq 0 ]]; then SNAKE_DDQN_TARGETS="terrain_sweep" "$REPO/scripts/setup.sh"; fi
start=$SECONDS
"$REPO/.catkin_ws/devel/lib/snake_ddqn/terrain_sweep" --out "$OUT" "${ARGS[@]}"
/usr/bin/python3 "$REPO/scripts/plot_sweep.py" --csv "$OUT/sweep.csv" --terrains "$REPO/config/terrains.yaml" "${PLOT_ARGS[@]}"
echo "[sweep] $((SECONDS - start)) s; results: $OUT"
