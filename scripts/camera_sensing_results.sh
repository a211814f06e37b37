#!/usr/bin/env bash
# A camera-sensing run's policies beside the baselines on the same footing: every seed's best.pt and the
# heuristic (paper task) or the heuristic and the avoider (obstacle task), all with task.goal_sensing camera, so
# the baselines steer by the detected beta with the search rule (turn the way the goal was last seen, else left;
# docs/vision.md). Each evaluation also writes <stem>_sensing.csv (was the goal in view at the start, when was it
# first seen), from which scripts/make_camera_table.py compares the policies on the episodes that start with the
# goal out of view. Evaluations go into the run's own layout (as scripts/run.sh writes them, the baselines under
# baselines/eval/), each skipped when its sensing CSV exists, so the script can be stopped and run again.
#
#   scripts/camera_sensing_results.sh --run DIR [--task paper|obstacles] [--episodes 50] [--jobs 2]
#                                     [--terrains "..."] [--layouts "..."] [--maps "..."] [--policies "..."]
#                                     [--faults FILE]
# DIR is a run of `scripts/run.sh [--task obstacles] --overrides config/camera_sensing.yaml`. The paper task's
# rows are the five terrains; the obstacle task's the layouts (default random_static random_blocking) on the
# terrains (default mud) and the named maps (default the nine of run.sh) on mud. Writes DIR/camera_table.{md,csv}.
# --faults FILE: a task override merged last over every evaluation (detection latency or drops, for example
# config/camera_faults/latency_1.yaml); the evaluations and the table go into DIR/faults/<FILE's name>/ in the
# same layout, the policies still DIR's. SNAKE_DDQN_EVALUATE: the snake_evaluate to run (default the workspace's).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUN=""
TASK=paper
EPISODES=50
JOBS=2
TERRAINS=""
LAYOUTS="random_static random_blocking"
MAPS="wall_gap pegboard corridor_bend crossing dead_end_line dead_end_angle maze_two_turns far_gap zig_zag"
POLICIES=""
FAULTS=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --run) RUN="$2"; shift 2 ;;
    --task) TASK="$2"; shift 2 ;;
    --episodes) EPISODES="$2"; shift 2 ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --terrains) TERRAINS="$2"; shift 2 ;;
    --layouts) LAYOUTS="$2"; shift 2 ;;
    --maps) MAPS="$2"; shift 2 ;;
    --policies) POLICIES="$2"; shift 2 ;;
    --faults) FAULTS="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "camera_sensing_results.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$RUN" && -d "$RUN" ]] ||
  { echo "camera_sensing_results.sh: --run '$RUN': expected a run directory" >&2; exit 2; }
RUN="$(realpath "$RUN")"
OUT_ROOT="$RUN"
if [[ -n "$FAULTS" ]]; then
  [[ -f "$FAULTS" ]] || { echo "camera_sensing_results.sh: --faults '$FAULTS': expected a YAML file" >&2; exit 2; }
  FAULTS="$(realpath "$FAULTS")"
  OUT_ROOT="$RUN/faults/$(basename "$FAULTS" .yaml)"
fi
[[ "$TASK" == paper || "$TASK" == obstacles ]] ||
  { echo "camera_sensing_results.sh: --task '$TASK': expected paper or obstacles" >&2; exit 2; }
[[ "$EPISODES" =~ ^[1-9][0-9]*$ ]] ||
  { echo "camera_sensing_results.sh: --episodes '$EPISODES': expected a positive integer" >&2; exit 2; }
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] ||
  { echo "camera_sensing_results.sh: --jobs '$JOBS': expected a positive integer" >&2; exit 2; }
if [[ "$TASK" == paper ]]; then
  TERRAINS="${TERRAINS:-concrete default metallic mud wooden}"
  POLICIES="${POLICIES:-checkpoint heuristic}"
else
  TERRAINS="${TERRAINS:-mud}"
  POLICIES="${POLICIES:-checkpoint heuristic avoider}"
fi
for policy in $POLICIES; do
  [[ " checkpoint heuristic avoider " == *" $policy "* ]] ||
    { echo "camera_sensing_results.sh: --policies: '$policy': expected checkpoint, heuristic or avoider" >&2; exit 2; }
done
EVALUATE="${SNAKE_DDQN_EVALUATE:-$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_evaluate}"  # the tests' build's own
[[ -x "$EVALUATE" ]] || { echo "camera_sensing_results.sh: $EVALUATE missing: run scripts/setup.sh first" >&2; exit 2; }
SEEDS=$(cd "$RUN" && ls -d seed_* 2>/dev/null | sed 's/seed_//' | sort -n | tr '\n' ' ')
[[ -n "$SEEDS" ]] || { echo "camera_sensing_results.sh: no seed_* in $RUN" >&2; exit 2; }
mkdir -p "$RUN/logs" "$RUN/camera_maps" "$OUT_ROOT"

# One line per evaluation: the output directory, the terrain, the policy, then snake_evaluate's own arguments.
jobs_file="$OUT_ROOT/camera_jobs.txt"
: > "$jobs_file"
add_row() {  # add_row ROW_NAME TERRAIN [extra snake_evaluate arguments]
  local row="$1" terrain="$2"; shift 2
  for policy in $POLICIES; do
    if [[ "$policy" == checkpoint ]]; then
      for seed in $SEEDS; do
        local out="$OUT_ROOT/seed_$seed/eval${row:+/$row}"
        printf '%s\t%s\t%s\t--policy checkpoint --checkpoint %s %s\n' "$out" "$terrain" checkpoint \
          "$RUN/seed_$seed/train/best.pt" "$*" >> "$jobs_file"
      done
    else
      printf '%s\t%s\t%s\t--policy %s %s\n' "$OUT_ROOT/baselines/eval${row:+/$row}" "$terrain" "$policy" "$policy" "$*" \
        >> "$jobs_file"
    fi
  done
}
if [[ "$TASK" == paper ]]; then
  for terrain in $TERRAINS; do add_row "" "$terrain"; done
else
  for layout in $LAYOUTS $MAPS; do
    printf 'task: {obstacles: %s}\n' "$layout" > "$RUN/camera_maps/$layout.yaml"
  done
  for layout in $LAYOUTS; do
    for terrain in $TERRAINS; do
      add_row "$layout" "$terrain" --overrides "$REPO/config/tasks/obstacles.yaml" \
        --overrides "$RUN/camera_maps/$layout.yaml"
    done
  done
  for map in $MAPS; do
    add_row "$map" mud --overrides "$REPO/config/tasks/obstacles.yaml" --overrides "$RUN/camera_maps/$map.yaml"
  done
fi

run_one() {
  local out="$1" terrain="$2" policy="$3" args="$4"
  [[ -f "$out/$policy/${terrain}_sensing.csv" ]] && return 0
  echo "[camera] $policy on ${out#"$RUN"/} / $terrain"
  local faults=()
  [[ -n "$FAULTS" ]] && faults=(--overrides "$FAULTS")
  # shellcheck disable=SC2086
  "$EVALUATE" --out "$out" --terrain "$terrain" --stem "$terrain" $args --episodes "$EPISODES" \
    --overrides "$REPO/config/camera_sensing.yaml" "${faults[@]}" >> "$RUN/logs/camera_evaluate.log" 2>&1
}
export -f run_one
export EVALUATE EPISODES REPO RUN FAULTS
tr '\t' '\n' < "$jobs_file" | xargs -d '\n' -n 4 -P "$JOBS" bash -c 'run_one "$@"' _
echo "camera sensing results, scripts/camera_sensing_results.sh at $(git -C "$REPO" rev-parse --short HEAD)" \
  > "$OUT_ROOT/CAMERA_COMMIT"
if [[ " $POLICIES " != *" checkpoint "* ]]; then
  echo "[camera] no table: it compares the seeds' policies with the baselines (--policies without checkpoint)"
  exit 0
fi
/usr/bin/python3 "$REPO/scripts/make_camera_table.py" --run "$OUT_ROOT" --task "$TASK" --terrains "$TERRAINS" \
  --layouts "$LAYOUTS" --maps "$MAPS" --out-md "$OUT_ROOT/camera_table.md" --out-csv "$OUT_ROOT/camera_table.csv"
echo "[camera] $OUT_ROOT/camera_table.md"
