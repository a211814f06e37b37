# config/planner.yaml's planner in the loop, trained among a mixture of long walls and narrow lanes
# (config/obstacles.yaml: random_mixed_walls, each episode one of random_long_walls and random_walls_moving): the
# long ways round of the one and the 1 m lanes of the other in one training (docs/navigation.md). Give it to the
# main job, alone or with a warm start from the shipped model in the same file:
#   scripts/run.sh --task obstacles --overrides config/planner_mixed_walls.yaml ...
navigation:
  enabled: true
task:
  obstacles: random_mixed_walls
