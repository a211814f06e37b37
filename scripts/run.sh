#!/usr/bin/env bash
# The main job of snake_ddqn: set-up, then the paper's protocol through the ROS nodes:
#   1. train on mud with Table I (662 episodes), one run per seed            (launch/train.launch)
#   2. evaluate each run's best.pt for 50 episodes on concrete, default, metallic, mud and wooden, and the
#      heuristic and random baselines on the same episodes                   (launch/evaluate_all.launch)
#   3. print Table II, write results/<run>/table2.{md,csv} and Figures 7-10 (PNG)
# Jobs run in parallel (a generated Makefile orders them; --jobs defaults to every training plus one slot for
# the baselines); each roslaunch has a master of its own on a local port. Prints progress while it trains and the time of every phase.
#
# usage: scripts/run.sh [--seeds "1 2 3"] [--episodes 662] [--eval-episodes 50] [--run NAME] [--jobs N]
#                       [--target double_dqn|dqn] [--overlap on|off] [--model NAME|FILE] [--no-baselines]
#                       [--train-terrain NAME] [--randomise FILE] [--overrides FILE] [--skip-setup]
# --model selects the physics model (config/models/; default: config/snake.yaml and gaits.yaml, the 120 Hz model;
# box_240hz: the previous one) for the trainings, the evaluations and the baselines alike.
# --train-terrain trains on another terrain than mud; --randomise FILE draws every training episode's terrain
# around it (a terrain_randomisation file, e.g. config/randomised.yaml with --train-terrain default);
# --overrides FILE merges run sections over the config of the trainings and evaluations (e.g. task: observation).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

SEEDS="1 2 3"
EPISODES=662
EVAL_EPISODES=50
RUN_NAME="$(date +%Y%m%d-%H%M%S)"
JOBS=""  # default: every training and baseline at once (see below)
SKIP_SETUP=0
TARGET=double_dqn
OVERLAP=""
MODEL=""
BASELINES=1
TRAIN_TERRAIN=mud
RANDOMISE=""
OVERRIDES=""
while (($#)); do
  case "$1" in
    --seeds) SEEDS="$2"; shift 2 ;;
    --episodes) EPISODES="$2"; shift 2 ;;
    --eval-episodes) EVAL_EPISODES="$2"; shift 2 ;;
    --run) RUN_NAME="$2"; shift 2 ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --skip-setup) SKIP_SETUP=1; shift ;;
    --target) TARGET="$2"; shift 2 ;;
    --overlap) OVERLAP="$2"; shift 2 ;;
    --model) MODEL="$2"; shift 2 ;;
    --no-baselines) BASELINES=0; shift ;;
    --train-terrain) TRAIN_TERRAIN="$2"; shift 2 ;;
    --randomise) RANDOMISE="$2"; shift 2 ;;
    --overrides) OVERRIDES="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$EPISODES" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --episodes '$EPISODES': expected a positive integer" >&2; exit 2; }
[[ "$EVAL_EPISODES" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --eval-episodes '$EVAL_EPISODES': expected a positive integer" >&2; exit 2; }
[[ "$TARGET" == double_dqn || "$TARGET" == dqn ]] || { echo "run.sh: --target '$TARGET': expected double_dqn or dqn" >&2; exit 2; }
[[ -z "$OVERLAP" || "$OVERLAP" == on || "$OVERLAP" == off ]] || { echo "run.sh: --overlap '$OVERLAP': expected on or off" >&2; exit 2; }
for seed in $SEEDS; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "run.sh: --seeds: '$seed' is not a non-negative integer" >&2; exit 2; }
done
for file in "$RANDOMISE" "$OVERRIDES"; do
  [[ -z "$file" || -f "$file" ]] || { echo "run.sh: '$file' is not a file (--randomise / --overrides)" >&2; exit 2; }
done
[[ -z "$RANDOMISE" ]] || RANDOMISE="$(realpath "$RANDOMISE")"
[[ -z "$OVERRIDES" ]] || OVERRIDES="$(realpath "$OVERRIDES")"
if [[ -z "$JOBS" ]]; then
  # All trainings at once, plus one slot for the baselines: with 3 seeds on 2 cores no core idles while the
  # last training runs alone (measured: 2 jobs left one seed training by itself for 5 minutes).
  JOBS=$(( $(wc -w <<<"$SEEDS") + BASELINES ))
  (( JOBS >= $(nproc) )) || JOBS=$(nproc)
fi
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --jobs '$JOBS': expected a positive integer" >&2; exit 2; }

phase_start=$SECONDS
phase() {  # prints how long the previous phase took, then names the next one
  echo "[run] $1 (previous phase took $((SECONDS - phase_start)) s)"
  phase_start=$SECONDS
}

echo "[run] set-up"
# Only what the main job runs is built here (the nodes, the URDF generator of their launch files, snake_probe,
# the messages); scripts/test.sh builds the rest: tests, tools, benchmarks.
if [[ $SKIP_SETUP -eq 0 ]]; then
  SNAKE_DDQN_TARGETS="train_node evaluate_node snake_urdf snake_probe snake_ddqn_generate_messages" "$REPO/scripts/setup.sh"
fi
export PATH="/usr/bin:$PATH"
# ROS setup files read unset variables: source them without -u.
set +u
# shellcheck disable=SC1091
source "$REPO/.catkin_ws/devel/setup.bash"
set -u
export ROS_HOSTNAME=localhost  # every master and node of the run on this machine only
if [[ -n "$MODEL" ]]; then  # a bad model name fails here, with the loader's message, not in every node
  "$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_probe" --model "$MODEL" --terrain mud --gait rectilinear --actions 0 \
    >/dev/null || { echo "run.sh: --model '$MODEL' (see above)" >&2; exit 2; }
fi
# The trainings' extra sections, merged in this order by each training (the run config's own merge).
train_files=()
[[ -z "$OVERRIDES" ]] || train_files+=("$OVERRIDES")
[[ -z "$RANDOMISE" ]] || train_files+=("$RANDOMISE")

OUT="$REPO/results/$RUN_NAME"
if [[ -e "$OUT" ]]; then
  echo "run.sh: $OUT already exists: choose another --run name" >&2
  exit 2
fi
mkdir -p "$OUT/logs"
export ROS_HOME="$OUT/ros_home"

# One make target per job; each roslaunch gets a master of its own on a port of its own.
MK="$OUT/jobs.mk"
port=11900
# An evaluation job succeeds only if every terrain wrote its summary (evaluation_table.py writes table.csv
# with a FAILED row when a node died).
summaries_exist() {  # summaries_exist <dir>: the shell test of the five summaries
  local t out=""
  for t in concrete default metallic mud wooden; do out+="${out:+ && }test -f $1/${t}_summary.csv"; done
  echo "$out"
}
launch_cmd() {  # launch_cmd <port> <log> <launch file> <args...>: a roslaunch with its own master
  local port="$1" log="$2"; shift 2
  echo "ROS_MASTER_URI=http://localhost:$port roslaunch -p $port snake_ddqn $*${MODEL:+ model:=$MODEL} > $log 2>&1"
}
{
  echo "# Generated by scripts/run.sh: the jobs of run $RUN_NAME."
  echo ".PHONY: all train"
  train_targets=""
  eval_targets=""
  for seed in $SEEDS; do
    dir="$OUT/seed_$seed"
    overrides="$dir/overrides.yaml"
    mkdir -p "$dir"
    printf 'agent:\n  target: %s\ntraining:\n  seed: %s\n  episodes: %s\n' "$TARGET" "$seed" "$EPISODES" > "$dir/run.yaml"
    # training.overlap_physics: absent keeps config/ddqn.yaml's value.
    [[ -z "$OVERLAP" ]] || printf '  overlap_physics: %s\n' "$([[ $OVERLAP == on ]] && echo true || echo false)" >> "$dir/run.yaml"
    # One overrides file per training: --overrides, --randomise, then this seed's settings, merged.
    /usr/bin/python3 "$REPO/scripts/merge_yaml.py" "${train_files[@]}" "$dir/run.yaml" > "$overrides"
    echo "$dir/train/latest.pt:"
    port=$((port + 1))
    echo "	$(launch_cmd $port "$OUT/logs/train_seed_$seed.log" train.launch output:=log publish_rate:=0 \
      output_dir:="$dir/train" overrides:="$overrides" terrain:="$TRAIN_TERRAIN"); touch $dir/done.train; test -f $dir/train/latest.pt"
    train_targets+=" $dir/train/latest.pt"
    echo "$dir/eval/checkpoint/table.csv: $dir/train/latest.pt"
    port=$((port + 1))
    echo "	$(launch_cmd $port "$OUT/logs/eval_seed_$seed.log" evaluate_all.launch policy:=checkpoint \
      checkpoint:="$dir/train/best.pt" episodes:="$EVAL_EPISODES" publish_rate:=0 output_dir:="$dir/eval/checkpoint"${OVERRIDES:+ overrides:=$OVERRIDES}) && $(summaries_exist "$dir/eval/checkpoint")"
    eval_targets+=" $dir/eval/checkpoint/table.csv"
  done
  # The baselines do not depend on training: evaluated once, on the same episodes.
  baseline_policies="heuristic random"
  [[ $BASELINES -eq 1 ]] || baseline_policies=""
  for policy in $baseline_policies; do
    echo "$OUT/baselines/eval/$policy/table.csv:"
    port=$((port + 1))
    echo "	$(launch_cmd $port "$OUT/logs/eval_$policy.log" evaluate_all.launch policy:=$policy \
      episodes:="$EVAL_EPISODES" publish_rate:=0 output_dir:="$OUT/baselines/eval/$policy"${OVERRIDES:+ overrides:=$OVERRIDES}) && $(summaries_exist "$OUT/baselines/eval/$policy")"
    eval_targets+=" $OUT/baselines/eval/$policy/table.csv"
  done
  echo "train:$train_targets"
  echo "all: train$eval_targets"
} > "$MK"

phase "training ($TARGET) on $TRAIN_TERRAIN${RANDOMISE:+ randomised by $RANDOMISE} (seeds: $SEEDS; $EPISODES episodes each) and evaluation (${EVAL_EPISODES} episodes per terrain), $JOBS jobs in parallel"
train_dirs=()
for seed in $SEEDS; do train_dirs+=("$OUT/seed_$seed/train"); done
/usr/bin/python3 "$REPO/scripts/progress.py" --episodes "$EPISODES" --interval 20 "${train_dirs[@]}" &
progress_pid=$!
train_start=$SECONDS
if ! make -f "$MK" -j"$JOBS" -k all > "$OUT/logs/make.log" 2>&1; then
  kill "$progress_pid" 2>/dev/null || true
  echo "[run] a job failed; the end of its log:" >&2
  grep -h "FATAL\|Error\|error" "$OUT"/logs/*.log | tail -20 >&2 || true
  tail -5 "$OUT/logs/make.log" >&2
  exit 1
fi
kill "$progress_pid" 2>/dev/null || true
wait "$progress_pid" 2>/dev/null || true
echo "[run] training and evaluation took $((SECONDS - train_start)) s"

phase "Table II and figures"
/usr/bin/python3 "$REPO/scripts/make_table2.py" --results "$OUT" --out-md "$OUT/table2.md" --out-csv "$OUT/table2.csv"
first_seed="${SEEDS%% *}"
/usr/bin/python3 "$REPO/scripts/plot_results.py" --train "$OUT/seed_$first_seed/train" \
  --eval "$OUT/seed_$first_seed/eval/checkpoint" --out "$OUT"
phase "done"
echo "[run] total $SECONDS s"
echo "[run] results: $OUT"
