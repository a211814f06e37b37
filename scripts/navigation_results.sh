#!/usr/bin/env bash
# The shipped obstacle model (models/obstacles.pt, trained without the planner) and the two baselines on the
# named maps, with the planner off and on (config/planner.yaml), as docs/navigation.md reports them: for
# each mode a results directory in the layout scripts/make_obstacle_table.py reads (the model as seed_1, the
# baselines under baselines/), then its table. Each evaluation is skipped when its summary exists, so the
# script can be stopped and run again. The trainings with the planner in the loop are
# `scripts/run.sh --task obstacles --overrides config/planner.yaml`.
#
#   scripts/navigation_results.sh [--out DIR] [--modes "off on"] [--terrains "mud default"]
#                                 [--maps "dead_end_line ..."] [--policies "checkpoint heuristic avoider"]
#                                 [--episodes 50]
# A mode's table has the rows of the policies evaluated so far (the baselines with the planner on are also in
# run.sh --task obstacles --overrides config/planner.yaml's table, on the same episodes).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$REPO/results/navigation"
MODES="off on"
TERRAINS="mud default"
MAPS="dead_end_line dead_end_angle maze_two_turns far_gap zig_zag"
EPISODES=50
POLICIES="checkpoint heuristic avoider"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --modes) MODES="$2"; shift 2 ;;
    --terrains) TERRAINS="$2"; shift 2 ;;
    --maps) MAPS="$2"; shift 2 ;;
    --episodes) EPISODES="$2"; shift 2 ;;
    --policies) POLICIES="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "navigation_results.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for mode in $MODES; do
  [[ "$mode" == off || "$mode" == on ]] || { echo "navigation_results.sh: --modes: '$mode': expected off or on" >&2; exit 2; }
done
for policy in $POLICIES; do
  [[ " checkpoint heuristic avoider " == *" $policy "* ]] ||
    { echo "navigation_results.sh: --policies: '$policy': expected checkpoint, heuristic or avoider" >&2; exit 2; }
done
[[ "$EPISODES" =~ ^[1-9][0-9]*$ ]] ||
  { echo "navigation_results.sh: --episodes '$EPISODES': expected a positive integer" >&2; exit 2; }
EVALUATE="$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_evaluate"
[[ -x "$EVALUATE" ]] || { echo "navigation_results.sh: $EVALUATE missing: run scripts/setup.sh first" >&2; exit 2; }
commit="$(git -C "$REPO" rev-parse --short HEAD)"

for mode in $MODES; do
  dir="$OUT/planner_$mode"
  mkdir -p "$dir/maps" "$dir/logs"
  planner=()
  [[ "$mode" == off ]] || planner=(--overrides "$REPO/config/planner.yaml")
  for map in $MAPS; do
    printf 'task: {obstacles: %s}\n' "$map" > "$dir/maps/$map.yaml"
    for terrain in $TERRAINS; do
      for policy in $POLICIES; do
        if [[ "$policy" == checkpoint ]]; then
          out="$dir/seed_1/eval/$map"
          args=(--policy checkpoint --checkpoint "$REPO/models/obstacles.pt")
        else
          out="$dir/baselines/eval/$map"
          args=(--policy "$policy")
        fi
        [[ -f "$out/$policy/${terrain}_summary.csv" ]] && continue
        echo "[navigation] planner $mode: $policy on $map / $terrain"
        "$EVALUATE" --out "$out" --terrain "$terrain" --stem "$terrain" "${args[@]}" --episodes "$EPISODES" \
          --overrides "$REPO/config/tasks/obstacles.yaml" --overrides "$dir/maps/$map.yaml" "${planner[@]}" \
          >> "$dir/logs/evaluate.log" 2>&1
      done
    done
  done
  echo "planner $mode, scripts/navigation_results.sh at $commit" > "$dir/COMMIT"
  /usr/bin/python3 "$REPO/scripts/make_obstacle_table.py" --results "$dir" --terrain "${TERRAINS%% *}" \
    --maps "$MAPS" --map-terrains "$TERRAINS" --out-md "$dir/obstacles.md" --out-csv "$dir/obstacles.csv" > /dev/null
  echo "[navigation] planner $mode: $dir/obstacles.md"
done
