#!/usr/bin/env bash
# The commands of the 40-episode validation measurement (docs/results/navigation/README.md), as run at ef98fac.
# Trains the three seeds of the mixed-walls fine-tune with 40 validation episodes, then evaluates best.pt on the
# five rows it missed (far_gap and zig_zag on mud and default, the maze on mud) with the planner (the episodes of run.sh's evaluations).
set -u
REPO=/work/main
BIN=$REPO/.catkin_ws/devel/lib/snake_ddqn
OUT=$REPO/results/nav_mixed_val40
mkdir -p $OUT
export ROS_HOME=$OUT/ros_home; mkdir -p $ROS_HOME
for s in 1 2 3; do
  $BIN/snake_train --output-dir $OUT/seed_$s/train --terrain mud --overrides "$(dirname "$0")/overrides_seed_$s.yaml" > $OUT/train_$s.log 2>&1 &
done
wait
echo "trained $(date)"
for map in dead_end_line dead_end_angle maze_two_turns far_gap zig_zag; do
  printf 'task: {obstacles: %s}\n' "$map" > $OUT/$map.yaml
done
jobs_running=0
for s in 1 2 3; do for row in far_gap:mud far_gap:default zig_zag:mud zig_zag:default maze_two_turns:mud; do map=${row%%:*}; terrain=${row##*:}; {
  $BIN/snake_evaluate --out $OUT/seed_$s/eval/$map --terrain $terrain --stem $terrain --policy checkpoint \
    --checkpoint $OUT/seed_$s/train/best.pt --episodes 50 --overrides $REPO/config/tasks/obstacles.yaml \
    --overrides $OUT/$map.yaml --overrides $REPO/config/planner.yaml >> $OUT/eval.log 2>&1 &
  jobs_running=$((jobs_running+1))
  if ((jobs_running >= 2)); then wait -n; jobs_running=$((jobs_running-1)); fi
}; done; done
wait
# The same evaluation of the earlier run's seed 1: must give its figures (49 of 50 on far_gap / mud).
$BIN/snake_evaluate --out $OUT/check --terrain mud --stem mud --policy checkpoint \
  --checkpoint $REPO/results/nav_mixed_1224/seed_1/train/best.pt --episodes 50 --overrides $REPO/config/tasks/obstacles.yaml \
  --overrides $OUT/far_gap.yaml --overrides $REPO/config/planner.yaml >> $OUT/eval.log 2>&1
echo "evaluated $(date)"
