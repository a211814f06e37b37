# Switches the global planner on for every tool and policy (docs/navigation.md): the task keeps a map of what
# the head's range sensor has seen, plans over it to the goal, and takes beta (Eq. 8) and the reward's beta
# term towards the plan's lookahead point; the baselines steer by that beta too. The episode still ends at the
# goal. Give it as an override file:
#   rosrun snake_ddqn snake_evaluate --overrides config/planner.yaml ...
#   roslaunch snake_ddqn evaluate.launch overrides:=$(rospack find snake_ddqn)/config/planner.yaml ...
#   scripts/run.sh --task obstacles --overrides config/planner.yaml ...
# The map's, the planner's and the following's keys are those of config/navigation.yaml.
navigation:
  enabled: true
