# config/planner.yaml's planner in the loop, trained among long walls (config/obstacles.yaml: random_long_walls)
# instead of the obstacle task's random_walls_moving: a training whose local goal must lead round ways of
# several metres (docs/navigation.md). Give it to the main job:
#   scripts/run.sh --task obstacles --overrides config/planner_long_walls.yaml ...
# Its evaluations run with the planner on every layout (run.sh gives each evaluation its layout last).
navigation:
  enabled: true
task:
  obstacles: random_long_walls
