#!/usr/bin/env bash
# The ensembles of docs/results/navigation/README.md ("Ensembles of the fine-tunes"): snake_evaluate with
# --checkpoint repeated (the members' mean Q), on the five long maps, mud and default, with the planner, the
# episodes of run.sh's evaluations (50 per row, seed 2021). No training: the members are best.pt (and latest.pt)
# of trainings already run:
#   long walls    scripts/run.sh --task obstacles --run nav_finetune_1224 (the long-wall fine-tune)
#   mixed         docs/results/navigation/mixed/longer/commands.sh (the mixed-walls fine-tune, 1324 episodes;
#                 nav_mixed_1224 is its first 662)
#   progress      scripts/run.sh --task obstacles --run nav_mixed_progress_1225 (the mixed-walls fine-tune trained
#                 at 1d38b53, the progress rule that was reverted; evaluated here with today's rule)
# Each ensemble's table has one "seed" per ensemble (seed_N/eval); the baselines' rows are nav_mixed_1224's.
set -u
REPO=/work/main
BIN=$REPO/.catkin_ws/devel/lib/snake_ddqn
R=$REPO/results
OUT=$R/nav_ensembles
MAPS="dead_end_line dead_end_angle maze_two_turns far_gap zig_zag"
export ROS_HOME=$OUT/ros_home; mkdir -p $ROS_HOME
for map in $MAPS; do printf 'task: {obstacles: %s}\n' "$map" > $OUT/$map.yaml; done
long() { echo "$R/nav_finetune_1224/seed_$1/train/best.pt"; }
mixed() { echo "$R/nav_mixed_longer/seed_$1/train/best.pt"; }
progress() { echo "$R/nav_mixed_progress_1225/seed_$1/train/best.pt"; }
# ensemble name, replica: the member files
members() {
  case $1 in
    mixed_seeds) echo "$(mixed 1) $(mixed 2) $(mixed 3)";;            # one ensemble
    snapshots) echo "$(mixed $2) $R/nav_mixed_longer/seed_$2/train/latest.pt $R/nav_mixed_1224/seed_$2/train/latest.pt";;
    six) echo "$(mixed 1) $(mixed 2) $(mixed 3) $(progress 1) $(progress 2) $(progress 3)";;  # one ensemble
    shipped_six) echo "$REPO/models/obstacles.pt $(members six)";;    # one ensemble
    shipped_mixed) echo "$REPO/models/obstacles.pt $(members mixed_seeds)";;  # one ensemble
    recipes) echo "$(long $2) $(mixed $2) $(progress $2)";;           # replica N: the three fine-tunes of seed N
    nine) echo "$(members recipes 1) $(members recipes 2) $(members recipes 3)";;  # one ensemble
  esac
}
evaluate() {  # ensemble replica map terrain
  local args=()
  for f in $(members $1 $2); do args+=(--checkpoint "$f"); done
  $BIN/snake_evaluate --out $OUT/$1/seed_$2/eval/$3 --terrain $4 --stem $4 --policy checkpoint "${args[@]}" \
    --episodes 50 --overrides $REPO/config/tasks/obstacles.yaml --overrides $OUT/$3.yaml \
    --overrides $REPO/config/planner.yaml >> $OUT/eval.log 2>&1
}
jobs_running=0
for e in "mixed_seeds 1" "snapshots 1" "snapshots 2" "snapshots 3" "six 1" "shipped_six 1" "shipped_mixed 1" \
         "recipes 1" "recipes 2" "recipes 3" "nine 1"; do
  for map in $MAPS; do for terrain in mud default; do
    evaluate $e $map $terrain &
    jobs_running=$((jobs_running+1))
    if ((jobs_running >= 2)); then wait -n; jobs_running=$((jobs_running-1)); fi
  done; done
done
wait
for e in mixed_seeds snapshots six shipped_six shipped_mixed recipes nine; do
  ln -sfn $R/nav_mixed_1224/baselines $OUT/$e/baselines
  PATH=/usr/bin:$PATH python3 $REPO/scripts/make_obstacle_table.py --results $OUT/$e --terrain mud --layouts "" \
    --maps "$MAPS" --map-terrains "mud default" --out-md $OUT/$e/obstacles.md --out-csv $OUT/$e/obstacles.csv
done
echo "evaluated $(date)"
