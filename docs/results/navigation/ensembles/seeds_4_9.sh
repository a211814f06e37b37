#!/usr/bin/env bash
# Three ensembles of three trainings of one recipe, disjoint seeds (docs/results/navigation/README.md, "Three
# ensembles of three"): the mixed-walls fine-tune of nav_mixed_1224 (662 episodes) trained six times more, seeds 4-9
# (its seed overrides with another seed; snake_train, the code of 1aae884), then evaluated as ensembles of seeds
# 1-3 (nav_mixed_1224's best.pt), 4-6 and 7-9, and of seeds 4-9, on the five long maps, mud and default, with
# the planner, the episodes of run.sh's evaluations.
set -u
REPO=/work/main
BIN=$REPO/.catkin_ws/devel/lib/snake_ddqn
R=$REPO/results
OUT=$R/nav_mixed_seeds_4_9
MAPS="dead_end_line dead_end_angle maze_two_turns far_gap zig_zag"
export ROS_HOME=$OUT/ros_home; mkdir -p $ROS_HOME
for s in 4 5 6 7 8 9; do
  mkdir -p $OUT/seed_$s
  sed "s/^  seed: 1$/  seed: $s/" $R/nav_mixed_1224/seed_1/overrides.yaml > $OUT/seed_$s/overrides.yaml
  grep -q "^  seed: $s$" $OUT/seed_$s/overrides.yaml || { echo "seed $s not set"; exit 1; }
  $BIN/snake_train --output-dir $OUT/seed_$s/train --terrain mud --overrides $OUT/seed_$s/overrides.yaml \
    > $OUT/train_$s.log 2>&1 &
done
wait
echo "trained $(date)"
for map in $MAPS; do printf 'task: {obstacles: %s}\n' "$map" > $OUT/$map.yaml; done
best() { for s in "$@"; do
  if ((s <= 3)); then echo "$R/nav_mixed_1224/seed_$s/train/best.pt"; else echo "$OUT/seed_$s/train/best.pt"; fi
done; }
evaluate() {  # table replica map terrain seeds...
  local table=$1 replica=$2 map=$3 terrain=$4; shift 4
  local args=()
  for f in $(best "$@"); do args+=(--checkpoint "$f"); done
  $BIN/snake_evaluate --out $OUT/$table/seed_$replica/eval/$map --terrain $terrain --stem $terrain --policy checkpoint \
    "${args[@]}" --episodes 50 --overrides $REPO/config/tasks/obstacles.yaml --overrides $OUT/$map.yaml \
    --overrides $REPO/config/planner.yaml >> $OUT/eval.log 2>&1
}
jobs_running=0
for e in "threes 1 1 2 3" "threes 2 4 5 6" "threes 3 7 8 9" "six 1 4 5 6 7 8 9"; do
  for map in $MAPS; do for terrain in mud default; do
    set -- $e
    evaluate $1 $2 $map $terrain "${@:3}" &
    jobs_running=$((jobs_running+1))
    if ((jobs_running >= 2)); then wait -n; jobs_running=$((jobs_running-1)); fi
  done; done
done
wait
for table in threes six; do
  ln -sfn $R/nav_mixed_1224/baselines $OUT/$table/baselines
  PATH=/usr/bin:$PATH python3 $REPO/scripts/make_obstacle_table.py --results $OUT/$table --terrain mud --layouts "" \
    --maps "$MAPS" --map-terrains "mud default" --out-md $OUT/$table/obstacles.md --out-csv $OUT/$table/obstacles.csv
done
echo "evaluated $(date)"
