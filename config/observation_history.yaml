# The history observation (task.yaml: observation) as an override file, for trainings and for evaluations of a
# policy trained on it (models/randomised.pt): scripts/run.sh --overrides, snake_train / terrain_sweep
# --overrides, evaluate.launch overrides:=$(find snake_ddqn)/config/observation_history.yaml.
task:
  observation: history
