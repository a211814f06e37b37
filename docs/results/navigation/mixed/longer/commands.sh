#!/usr/bin/env bash
# The commands of the longer mixed-walls fine-tune (docs/results/navigation/README.md), as run at eb7d034 (the
# code of the run's trainings). Resumes each of the three trainings of `scripts/run.sh --task obstacles --run
# nav_mixed_1224` (662 episodes) to 1324 episodes (overrides_seed_N.yaml: the run's seed overrides with
# training.episodes 1324), then evaluates best.pt on the five long maps, mud and default, with the planner (the
# episodes of run.sh's evaluations; the baselines' rows are the run's).
set -u
REPO=/work/main
BIN=$REPO/.catkin_ws/devel/lib/snake_ddqn
OUT=$REPO/results/nav_mixed_longer
mkdir -p $OUT
export ROS_HOME=$OUT/ros_home; mkdir -p $ROS_HOME
for s in 1 2 3; do
  rm -rf $OUT/seed_$s/train; mkdir -p $OUT/seed_$s
  cp -a $REPO/results/nav_mixed_1224/seed_$s/train $OUT/seed_$s/train
  $BIN/snake_train --output-dir $OUT/seed_$s/train --terrain mud --overrides "$(dirname "$0")/overrides_seed_$s.yaml" \
    --resume > $OUT/train_$s.log 2>&1 &
done
wait
echo "trained $(date)"
for map in dead_end_line dead_end_angle maze_two_turns far_gap zig_zag; do
  printf 'task: {obstacles: %s}\n' "$map" > $OUT/$map.yaml
done
jobs_running=0
for s in 1 2 3; do for map in dead_end_line dead_end_angle maze_two_turns far_gap zig_zag; do for terrain in mud default; do {
  $BIN/snake_evaluate --out $OUT/seed_$s/eval/$map --terrain $terrain --stem $terrain --policy checkpoint \
    --checkpoint $OUT/seed_$s/train/best.pt --episodes 50 --overrides $REPO/config/tasks/obstacles.yaml \
    --overrides $OUT/$map.yaml --overrides $REPO/config/planner.yaml >> $OUT/eval.log 2>&1 &
  jobs_running=$((jobs_running+1))
  if ((jobs_running >= 2)); then wait -n; jobs_running=$((jobs_running-1)); fi
}; done; done; done
wait
ln -sfn $REPO/results/nav_mixed_1224/baselines $OUT/baselines
PATH=/usr/bin:$PATH python3 $REPO/scripts/make_obstacle_table.py --results $OUT --terrain mud --layouts "" \
  --maps "dead_end_line dead_end_angle maze_two_turns far_gap zig_zag" --map-terrains "mud default" \
  --out-md $OUT/obstacles.md --out-csv $OUT/obstacles.csv
echo "evaluated $(date)"
