# The obstacle task as an override file (train.launch / evaluate.launch task:=obstacles, scripts/run.sh --task
# obstacles, snake_train / snake_evaluate --overrides): the state with the range sensor (task.yaml:
# observation obstacles) among random static obstacles (config/obstacles.yaml: random_static). A launch's
# map:= argument names another layout.
task:
  observation: obstacles
  obstacles: random_static
