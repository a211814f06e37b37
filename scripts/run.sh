#!/usr/bin/env bash
# The main job of snake_ddqn: set-up, then the paper's protocol through the ROS nodes:
#   1. train on mud with Table I (662 episodes), one run per seed            (launch/train.launch)
#   2. evaluate each run's best.pt for 50 episodes on concrete, default, metallic, mud and wooden, and the
#      heuristic and random baselines on the same episodes                   (launch/evaluate_all.launch)
#   3. print Table II, write <results>/<run>/table2.{md,csv}, Figures 7-10 and the first seed's test paths on the
#      training terrain (paths_checkpoint.png, scripts/plot_paths.py), and each seed's policy file
#      (seed_<n>/policy.pt, snake_export_policy: what models/ ships)
# Jobs run in parallel (a generated Makefile orders them; --jobs defaults to every training plus one slot for
# the baselines); each roslaunch has a master of its own on a local port. Prints progress while it trains and the time of every phase.
#
# usage: scripts/run.sh [--seeds "1 2 3"] [--episodes 662] [--eval-episodes 50] [--run NAME] [--jobs N]
#                       [--target double_dqn|dqn] [--overlap on|off] [--model NAME|FILE] [--no-baselines]
#                       [--train-terrain NAME] [--randomise FILE] [--overrides FILE]... [--skip-setup]
#                       [--task paper|obstacles] [--machines FILE] [--first-port N] [--results-dir DIR] [--resume]
# --resume finishes a run that stopped (or was stopped): with the same arguments as it started with (kept in
# <results>/<run>/run_args), every job whose output is there is skipped (a finished training, an evaluation that
# wrote its summaries), the rest run again; without it an existing --run is refused.
# --results-dir DIR: the run's directory is DIR/<run>, <results>/<run> here (default: the repository's results/).
# --model selects the physics model (config/models/; default: config/snake.yaml and gaits.yaml, the 120 Hz model;
# box_240hz: the previous one) for the trainings, the evaluations and the baselines alike.
# --train-terrain trains on another terrain than mud; --randomise FILE draws every training episode's terrain
# around it (a terrain_randomisation file, e.g. config/randomised.yaml with --train-terrain default);
# --overrides FILE merges run sections over the config of the trainings and evaluations (e.g. task: observation);
# repeatable: the files are merged in order (a later file's value replaces an earlier one's, key by key) into
# <results>/<run>/overrides.yaml, which every training and evaluation of the run reads.
# --task obstacles: the obstacle task (config/tasks/obstacles.yaml: the range sensor's state, 6 random static
# obstacles, crates, posts, planks and wall pieces, 3 of them across the line to the goal, and 2 moving; best.pt
# by validation): trains on the training terrain among those layouts (random_walls_moving), evaluates each seed's
# best.pt, the heuristic and the reactive avoider on every terrain with random static, with moving obstacles and
# with three across the straight line (random_static, random_moving, random_blocking) and on every named map (on
# the training terrain and on default), and writes
# <results>/<run>/obstacles.{md,csv} (scripts/make_obstacle_table.py) and the learning curves. Not with --machines.
# --machines spreads the jobs over the machines of FILE (config/machines.example.yaml; docs/several_machines.md):
# each job's nodes run on a machine through roslaunch <machine> (scripts/machine_job.sh), its outputs are copied
# back here, a failed job is re-run; default: every job on this machine. --first-port: the masters' ports follow it.
# A machine that stops answering (network gone, SSH connection left open) is detected by SSH keep-alives and a
# watchdog within keepalive_interval x (keepalive_count + 2) + 10 s (defaults 10 s and 5: 80 s, in FILE), its job
# re-run elsewhere, and no job goes there again in this run.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUN_ARGS="$*"  # for the policy files' provenance
RESUME=0

SEEDS="1 2 3"
EPISODES=662
EVAL_EPISODES=50
RUN_NAME="$(date +%Y%m%d-%H%M%S)"
JOBS=""  # default: every training and baseline at once (see below); with --machines: every slot
SKIP_SETUP=0
TARGET=double_dqn
OVERLAP=""
MODEL=""
BASELINES=1
TRAIN_TERRAIN=mud
RANDOMISE=""
OVERRIDE_FILES=()  # --overrides, in order
OVERRIDES=""  # their merge, <results>/<run>/overrides.yaml
MACHINES_FILE=""
FIRST_PORT=11900
RESULTS_DIR="$REPO/results"
TASK=paper
# The obstacle task's evaluation rows: layouts evaluated on every terrain, and named maps (the four of the obstacle
# task, then the five with long ways round of docs/navigation.md) on the training terrain and on default.
OBSTACLE_LAYOUTS="random_static random_moving random_blocking"
OBSTACLE_MAPS="wall_gap pegboard corridor_bend crossing dead_end_line dead_end_angle maze_two_turns far_gap zig_zag"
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
    --overrides) OVERRIDE_FILES+=("$2"); shift 2 ;;
    --machines) MACHINES_FILE="$2"; shift 2 ;;
    --first-port) FIRST_PORT="$2"; shift 2 ;;
    --results-dir) RESULTS_DIR="$2"; shift 2 ;;
    --task) TASK="$2"; shift 2 ;;
    --resume) RESUME=1; shift ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$EPISODES" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --episodes '$EPISODES': expected a positive integer" >&2; exit 2; }
[[ "$EVAL_EPISODES" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --eval-episodes '$EVAL_EPISODES': expected a positive integer" >&2; exit 2; }
[[ "$TARGET" == double_dqn || "$TARGET" == dqn ]] || { echo "run.sh: --target '$TARGET': expected double_dqn or dqn" >&2; exit 2; }
[[ -z "$OVERLAP" || "$OVERLAP" == on || "$OVERLAP" == off ]] || { echo "run.sh: --overlap '$OVERLAP': expected on or off" >&2; exit 2; }
[[ "$TASK" == paper || "$TASK" == obstacles ]] || { echo "run.sh: --task '$TASK': expected paper or obstacles" >&2; exit 2; }
# The named maps' terrains: the training terrain, and default unless it is the training terrain.
MAP_TERRAINS="$TRAIN_TERRAIN"
[[ "$TRAIN_TERRAIN" == default ]] || MAP_TERRAINS+=" default"
[[ "$TASK" == paper || -z "$MACHINES_FILE" ]] ||
  { echo "run.sh: --task obstacles runs on this machine only: expected no --machines" >&2; exit 2; }
for seed in $SEEDS; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "run.sh: --seeds: '$seed' is not a non-negative integer" >&2; exit 2; }
done
for file in "$RANDOMISE" "${OVERRIDE_FILES[@]}"; do
  [[ -z "$file" || -f "$file" ]] || { echo "run.sh: '$file' is not a file (--randomise / --overrides)" >&2; exit 2; }
done
[[ -z "$RANDOMISE" ]] || RANDOMISE="$(realpath "$RANDOMISE")"
for i in "${!OVERRIDE_FILES[@]}"; do OVERRIDE_FILES[i]="$(realpath "${OVERRIDE_FILES[i]}")"; done
RESULTS_DIR="$(realpath -m "$RESULTS_DIR")"
JOBS_GIVEN="$JOBS"
if [[ -z "$JOBS" ]]; then
  # All trainings at once, plus one slot for the baselines: with 3 seeds on 2 cores no core idles while the
  # last training runs alone (measured: 2 jobs left one seed training by itself for 5 minutes).
  JOBS=$(( $(wc -w <<<"$SEEDS") + BASELINES ))
  (( JOBS >= $(nproc) )) || JOBS=$(nproc)
fi
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --jobs '$JOBS': expected a positive integer" >&2; exit 2; }
[[ "$FIRST_PORT" =~ ^[1-9][0-9]*$ ]] && ((FIRST_PORT <= 65000)) ||
  { echo "run.sh: --first-port '$FIRST_PORT': expected an integer in [1, 65000]" >&2; exit 2; }
if [[ -n "$MACHINES_FILE" ]]; then
  # shellcheck source=scripts/machines_ssh.sh
  source "$REPO/scripts/machines_ssh.sh"
  MACHINES_DIR="$(mktemp -d)"  # moved into the run directory once it exists
  /usr/bin/python3 "$REPO/scripts/machines.py" "$MACHINES_FILE" "$MACHINES_DIR" || exit 2
  read_machines "$MACHINES_DIR/machines.tsv"
fi

phase_start=$SECONDS
phase() {  # prints how long the previous phase took, then names the next one
  echo "[run] $1 (previous phase took $((SECONDS - phase_start)) s)"
  phase_start=$SECONDS
}

echo "[run] set-up"
# Only what the main job runs is built here (the nodes, the URDF generator of their launch files, snake_probe,
# the messages); scripts/test.sh builds the rest: tests, tools, benchmarks.
if [[ $SKIP_SETUP -eq 0 ]]; then
  SNAKE_DDQN_TARGETS="train_node evaluate_node snake_urdf snake_probe snake_evaluate snake_export_policy snake_ddqn_generate_messages" \
    "$REPO/scripts/setup.sh"
fi
export PATH="/usr/bin:$PATH"
# ROS setup files read unset variables: source them without -u.
set +u
# shellcheck disable=SC1091
source "$REPO/.catkin_ws/devel/setup.bash"
set -u
export ROS_HOSTNAME=localhost  # every master and node of the run on this machine only
if [[ -n "$MACHINES_FILE" ]]; then
  # The machines' nodes must reach this machine's masters and roslaunch, and these their nodes: every address
  # advertised is one the others can connect to (the nodes' from their env loaders).
  slots=0
  for i in "${!M_NAME[@]}"; do
    rc=0
    host="$(check_machine "$i")" || rc=$?
    ((rc == 0)) || exit "$rc"
    echo "$host" > "$MACHINES_DIR/${M_NAME[i]}.ros_hostname"
    if [[ -z "$FILE_MASTER_ADDRESS" ]]; then  # the address this machine reaches the first machine from
      ip_address="$(getent ahostsv4 "${M_ADDRESS[i]}" | head -1 | cut -d' ' -f1)"
      FILE_MASTER_ADDRESS="$(ip -o route get "$ip_address" 2>/dev/null | sed -n 's/.* src \([^ ]*\).*/\1/p')"
      [[ -n "$FILE_MASTER_ADDRESS" ]] ||
        { echo "run.sh: no route to machine ${M_NAME[i]} (${M_ADDRESS[i]}): set master_address in $MACHINES_FILE" >&2; exit 2; }
    fi
    if is_loopback "$FILE_MASTER_ADDRESS" && ! is_loopback "$host"; then
      echo "run.sh: master_address '$FILE_MASTER_ADDRESS' is a loopback address, which the nodes of machine ${M_NAME[i]} ($host) cannot reach: expected this machine's address on their network" >&2
      exit 2
    elif ! is_loopback "$FILE_MASTER_ADDRESS" && is_loopback "$host"; then
      echo "run.sh: machine ${M_NAME[i]}: its env loader sets ROS_HOSTNAME/ROS_IP '$host', which the master at $FILE_MASTER_ADDRESS cannot reach: expected the host's network address" >&2
      exit 2
    fi
    slots=$((slots + M_JOBS[i]))
  done
  export MASTER_ADDRESS="$FILE_MASTER_ADDRESS" ROS_HOSTNAME="$FILE_MASTER_ADDRESS" ATTEMPTS RUN_NAME
  [[ -n "$JOBS_GIVEN" ]] || JOBS=$slots
  echo "[run] machines: ${M_NAME[*]} ($slots jobs at once); masters on $MASTER_ADDRESS; at most $ATTEMPTS attempts per job; a machine silent for $((KEEPALIVE_INTERVAL * KEEPALIVE_COUNT)) s is lost"
fi
if [[ -n "$MODEL" ]]; then  # a bad model name fails here, with the loader's message, not in every node
  "$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_probe" --model "$MODEL" --terrain mud --gait rectilinear --actions 0 \
    >/dev/null || { echo "run.sh: --model '$MODEL' (see above)" >&2; exit 2; }
fi
OUT="$RESULTS_DIR/$RUN_NAME"
# The run's arguments without --resume (and --skip-setup, which changes nothing of the run's results).
RUN_KEY="$(sed -E ':again; s/(^| )--(resume|skip-setup)( |$)/ /; t again; s/^ +| +$//g; s/  +/ /g' <<<"$RUN_ARGS")"
if [[ -e "$OUT" && $RESUME -eq 0 ]]; then
  echo "run.sh: $OUT already exists: choose another --run name, or --resume to finish it" >&2
  exit 2
fi
if [[ $RESUME -eq 1 && -e "$OUT" ]]; then
  [[ -f "$OUT/run_args" ]] || { echo "run.sh: --resume: $OUT/run_args missing: not a run of this script" >&2; exit 2; }
  [[ "$(cat "$OUT/run_args")" == "$RUN_KEY" ]] ||
    { echo "run.sh: --resume: $OUT was started with '$(cat "$OUT/run_args")', not '$RUN_KEY'" >&2; exit 2; }
  echo "[run] resuming $OUT: finished jobs are skipped"
fi
merged_overrides=""
if ((${#OVERRIDE_FILES[@]})); then  # merged before the run's directory is made: a bad file leaves nothing behind
  merged_overrides="$(mktemp)"
  /usr/bin/python3 "$REPO/scripts/merge_yaml.py" "${OVERRIDE_FILES[@]}" > "$merged_overrides" ||
    { rm -f "$merged_overrides"; echo "run.sh: --overrides: the files could not be merged (see above)" >&2; exit 2; }
fi
mkdir -p "$OUT/logs"
echo "$RUN_KEY" > "$OUT/run_args"
if [[ -n "$merged_overrides" ]]; then
  OVERRIDES="$OUT/overrides.yaml"
  mv "$merged_overrides" "$OVERRIDES"
  chmod 644 "$OVERRIDES"
fi
# The trainings' extra sections, merged in this order into each training's overrides file.
train_files=()
[[ "$TASK" == paper ]] || train_files+=("$REPO/config/tasks/$TASK.yaml")
[[ -z "$OVERRIDES" ]] || train_files+=("$OVERRIDES")
[[ -z "$RANDOMISE" ]] || train_files+=("$RANDOMISE")
export ROS_HOME="$OUT/ros_home"
if [[ -n "$MACHINES_FILE" ]]; then
  mv "$MACHINES_DIR" "$OUT/machines"
  export OUT MACHINES_DIR="$OUT/machines"
  LAUNCH_DIR="$(rospack find snake_ddqn)/launch"
fi

# One make target per job; each roslaunch gets a master of its own on a port of its own.
MK="$OUT/jobs.mk"
port=$FIRST_PORT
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
# The evaluations wait for every training of this machine (AFTER_TRAINING, an order-only prerequisite):
# a training's rate is then what it is while it shares the cores with the other trainings only, and
# progress.py's estimate from that rate holds. A lower priority does not do it: roslaunch starts each node
# in a session of its own (setsid), and with the kernel's autogroups a nice value only counts within its
# session; the baselines' ten evaluation nodes halved the trainings' rate for their first 4 minutes
# (measured). The cores are as busy either way, and the evaluations' results do not depend on when they run.
AFTER_TRAINING=" | train"
[[ -z "$MACHINES_FILE" ]] || AFTER_TRAINING=""  # on several machines the evaluations run elsewhere
# machine_cmd <job> <output dir> <input|-> <check> <port> <launch file> <args...>: the job on the machines
# (scripts/machine_job.sh; @RUN@ in the arguments is the run directory on the machine), for the Makefile.
machine_cmd() {
  local job="$1" rel_dir="$2" input="$3" check="$4" port="$5" launch="$6"
  shift 6
  echo "$REPO/scripts/machine_job.sh $job $rel_dir $input '${check//\$/\$\$}' $port $LAUNCH_DIR/$launch $*${MODEL:+ model:=$MODEL}"
}
# A remote job is checked where a local one only looks for its last file: every file and every episode.
training_complete() {  # training_complete <dir>
  echo "test -f $1/latest.pt && test -f $1/best.pt && test \$((\$(wc -l < $1/episodes.csv) - 1)) -ge $EPISODES"
}
# obstacle_eval_jobs <policy> <eval dir> <prerequisite> [launch args...]: the obstacle task's evaluation jobs of one
# policy, <eval dir>/<layout>/<policy>/<terrain>_summary.csv: each layout of OBSTACLE_LAYOUTS on every terrain
# (evaluate_all.launch), each map of OBSTACLE_MAPS on each terrain of MAP_TERRAINS (evaluate.launch).
obstacle_eval_jobs() {
  local policy="$1" eval_dir="$2" prerequisite="$3" layout target
  shift 3
  for layout in $OBSTACLE_LAYOUTS; do
    target="$eval_dir/$layout/$policy/table.csv"
    echo "$target: $prerequisite$AFTER_TRAINING"
    port=$((port + 1))
    echo "	$(launch_cmd $port "$OUT/logs/eval_$(basename "$(dirname "$eval_dir")")_${layout}_$policy.log" \
      evaluate_all.launch task:=obstacles map:=$layout policy:=$policy "$@" episodes:="$EVAL_EPISODES" publish_rate:=0 \
      output_dir:="$eval_dir/$layout/$policy"${OVERRIDES:+ overrides:=$OVERRIDES}) && $(summaries_exist "$eval_dir/$layout/$policy")"
    eval_targets+=" $target"
  done
  for layout in $OBSTACLE_MAPS; do
    for terrain in $MAP_TERRAINS; do
      target="$eval_dir/$layout/$policy/${terrain}_summary.csv"
      echo "$target: $prerequisite$AFTER_TRAINING"
      port=$((port + 1))
      echo "	$(launch_cmd $port "$OUT/logs/eval_$(basename "$(dirname "$eval_dir")")_${layout}_${terrain}_$policy.log" \
        evaluate.launch task:=obstacles map:=$layout terrain:=$terrain policy:=$policy "$@" \
        episodes:="$EVAL_EPISODES" publish_rate:=0 output:=log output_dir:="$eval_dir/$layout/$policy"${OVERRIDES:+ overrides:=$OVERRIDES}); test -f $target"
      eval_targets+=" $target"
    done
  done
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
    if [[ -z "$MACHINES_FILE" ]]; then
      echo "	$(launch_cmd $port "$OUT/logs/train_seed_$seed.log" train.launch output:=log publish_rate:=0 \
        output_dir:="$dir/train" overrides:="$overrides" terrain:="$TRAIN_TERRAIN"); touch $dir/done.train; test -f $dir/train/latest.pt"
    else
      echo "	$(machine_cmd train_seed_$seed seed_$seed/train - "$(training_complete "$dir/train")" $port train.launch \
        output:=log publish_rate:=0 output_dir:=@RUN@/seed_$seed/train overrides:="$overrides" terrain:="$TRAIN_TERRAIN") && touch $dir/done.train"
    fi
    train_targets+=" $dir/train/latest.pt"
    if [[ "$TASK" == obstacles ]]; then
      obstacle_eval_jobs checkpoint "$dir/eval" "$dir/train/latest.pt" checkpoint:="$dir/train/best.pt"
      continue
    fi
    echo "$dir/eval/checkpoint/table.csv: $dir/train/latest.pt$AFTER_TRAINING"
    port=$((port + 1))
    if [[ -z "$MACHINES_FILE" ]]; then
      echo "	$(launch_cmd $port "$OUT/logs/eval_seed_$seed.log" evaluate_all.launch policy:=checkpoint \
        checkpoint:="$dir/train/best.pt" episodes:="$EVAL_EPISODES" publish_rate:=0 output_dir:="$dir/eval/checkpoint"${OVERRIDES:+ overrides:=$OVERRIDES}) && $(summaries_exist "$dir/eval/checkpoint")"
    else
      echo "	$(machine_cmd eval_seed_$seed seed_$seed/eval/checkpoint seed_$seed/train/best.pt \
        "test -f $dir/eval/checkpoint/table.csv && $(summaries_exist "$dir/eval/checkpoint")" $port evaluate_all.launch \
        policy:=checkpoint checkpoint:=@RUN@/seed_$seed/train/best.pt episodes:="$EVAL_EPISODES" publish_rate:=0 \
        output_dir:=@RUN@/seed_$seed/eval/checkpoint${OVERRIDES:+ overrides:=$OVERRIDES})"
    fi
    eval_targets+=" $dir/eval/checkpoint/table.csv"
  done
  # The baselines do not depend on training: evaluated once, on the same episodes.
  baseline_policies="heuristic random"
  [[ "$TASK" == paper ]] || baseline_policies="heuristic avoider"
  [[ $BASELINES -eq 1 ]] || baseline_policies=""
  for policy in $baseline_policies; do
    if [[ "$TASK" == obstacles ]]; then
      obstacle_eval_jobs "$policy" "$OUT/baselines/eval" ""
      continue
    fi
    echo "$OUT/baselines/eval/$policy/table.csv:$AFTER_TRAINING"
    port=$((port + 1))
    if [[ -z "$MACHINES_FILE" ]]; then
      echo "	$(launch_cmd $port "$OUT/logs/eval_$policy.log" evaluate_all.launch policy:=$policy \
        episodes:="$EVAL_EPISODES" publish_rate:=0 output_dir:="$OUT/baselines/eval/$policy"${OVERRIDES:+ overrides:=$OVERRIDES}) && $(summaries_exist "$OUT/baselines/eval/$policy")"
    else
      echo "	$(machine_cmd eval_$policy baselines/eval/$policy - \
        "test -f $OUT/baselines/eval/$policy/table.csv && $(summaries_exist "$OUT/baselines/eval/$policy")" $port \
        evaluate_all.launch policy:=$policy episodes:="$EVAL_EPISODES" publish_rate:=0 \
        output_dir:=@RUN@/baselines/eval/$policy${OVERRIDES:+ overrides:=$OVERRIDES})"
    fi
    eval_targets+=" $OUT/baselines/eval/$policy/table.csv"
  done
  echo "train:$train_targets"
  echo "all: train$eval_targets"
} > "$MK"

phase "training ($TARGET) on $TRAIN_TERRAIN${RANDOMISE:+ randomised by $RANDOMISE} (seeds: $SEEDS; $EPISODES episodes each) and evaluation (${EVAL_EPISODES} episodes per terrain), $JOBS jobs in parallel"
train_dirs=()
for seed in $SEEDS; do train_dirs+=("$OUT/seed_$seed/train"); done
progress_pid=""
if [[ -z "$MACHINES_FILE" ]]; then  # on machines the trainings' files arrive at the end: machine_job.sh reports
  /usr/bin/python3 "$REPO/scripts/progress.py" --episodes "$EPISODES" --interval 20 "${train_dirs[@]}" &
  progress_pid=$!
fi
train_start=$SECONDS
# File descriptor 3: machine_job.sh's messages on the console (make's own output goes to make.log).
if ! make -f "$MK" -j"$JOBS" -k all 3>&1 > "$OUT/logs/make.log" 2>&1; then
  kill "$progress_pid" 2>/dev/null || true
  echo "[run] a job failed; the end of its log:" >&2
  grep -h "FATAL\|Error\|error" "$OUT"/logs/*.log | tail -20 >&2 || true
  tail -5 "$OUT/logs/make.log" >&2
  exit 1
fi
kill "$progress_pid" 2>/dev/null || true
wait "$progress_pid" 2>/dev/null || true
echo "[run] training and evaluation took $((SECONDS - train_start)) s"

first_seed="${SEEDS%% *}"
# Each seed's policy file (docs/policy_files.md): its best.pt without the replay memory and the optimiser's
# state, from the run_config.yaml the training wrote beside it; what models/ ships.
commit="$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)"
for seed in $SEEDS; do
  "$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_export_policy" --checkpoint "$OUT/seed_$seed/train/best.pt" \
    --output "$OUT/seed_$seed/policy.pt" --note "scripts/run.sh $RUN_ARGS at $commit, seed $seed" >> "$OUT/logs/export.log"
done
PATH_EPISODES=10
# paths_figure <png> <policy args> <layout>...: the first seed's (or a baseline's) test paths, one panel per
# layout (snake_evaluate --paths on the training terrain, PATH_EPISODES episodes), drawn by plot_paths.py.
paths_figure() {
  local png="$1" policy="$2" layout files=()
  shift 2
  for layout in "$@"; do
    local overrides=()
    # The layout's file last: an --overrides file's task.obstacles (the training's layout) must not replace it.
    [[ "$TASK" == paper ]] || overrides=(--overrides "$REPO/config/tasks/$TASK.yaml")
    [[ -z "$OVERRIDES" ]] || overrides+=(--overrides "$OVERRIDES")
    [[ "$TASK" == paper ]] || overrides+=(--overrides "$OUT/paths/$layout.yaml")
    mkdir -p "$OUT/paths"
    printf 'task: {obstacles: %s}\n' "$layout" > "$OUT/paths/$layout.yaml"
    "$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_evaluate" --out "$OUT/paths" --terrain "$TRAIN_TERRAIN" \
      --stem "$layout" $policy --episodes "$PATH_EPISODES" --paths "${overrides[@]}" ${MODEL:+--model "$MODEL"} \
      >> "$OUT/logs/paths.log"
    files+=("$OUT/paths/$(sed 's/.*--policy \([^ ]*\).*/\1/' <<<"$policy")/${layout}_paths.yaml=$layout")
  done
  /usr/bin/python3 "$REPO/scripts/plot_paths.py" --out "$png" --episodes "$PATH_EPISODES" "${files[@]}"
}
if [[ "$TASK" == obstacles ]]; then
  phase "the obstacle table, the learning curves and the test paths"
  /usr/bin/python3 "$REPO/scripts/make_obstacle_table.py" --results "$OUT" --terrain "$TRAIN_TERRAIN" \
    --layouts "$OBSTACLE_LAYOUTS" --maps "$OBSTACLE_MAPS" --map-terrains "$MAP_TERRAINS" --out-md "$OUT/obstacles.md" --out-csv "$OUT/obstacles.csv"
  /usr/bin/python3 "$REPO/scripts/plot_results.py" --train "$OUT/seed_$first_seed/train" --out "$OUT"
  paths_figure "$OUT/paths_checkpoint.png" "--policy checkpoint --checkpoint $OUT/seed_$first_seed/train/best.pt" \
    $OBSTACLE_MAPS random_blocking
  for policy in $baseline_policies; do
    paths_figure "$OUT/paths_$policy.png" "--policy $policy" $OBSTACLE_MAPS random_blocking
  done
  phase "done"
  echo "[run] total $SECONDS s"
  echo "[run] results: $OUT"
  exit 0
fi
phase "Table II and figures"
/usr/bin/python3 "$REPO/scripts/make_table2.py" --results "$OUT" --out-md "$OUT/table2.md" --out-csv "$OUT/table2.csv"
/usr/bin/python3 "$REPO/scripts/plot_results.py" --train "$OUT/seed_$first_seed/train" \
  --eval "$OUT/seed_$first_seed/eval/checkpoint" --out "$OUT"
paths_figure "$OUT/paths_checkpoint.png" "--policy checkpoint --checkpoint $OUT/seed_$first_seed/train/best.pt" none
phase "done"
echo "[run] total $SECONDS s"
echo "[run] results: $OUT"
