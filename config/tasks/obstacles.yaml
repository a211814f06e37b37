# The obstacle task as an override file (train.launch / evaluate.launch task:=obstacles, scripts/run.sh --task
# obstacles, snake_train / snake_evaluate --overrides): the state with the range sensor (task.yaml:
# observation obstacles) among random static obstacles, three of the six across the straight line to the goal
# (config/obstacles.yaml: random_blocking). A launch's map:= argument names another layout.
task:
  observation: obstacles
  obstacles: random_blocking   # uniform placement (random_static) rarely blocks the line: little to learn from
training:
  # best.pt: the highest mean reward of 20 greedy episodes every 50 (ddqn.yaml: validation_*), not the highest
  # single training episode's reward, which among random layouts favours a lucky, nearly empty one.
  model_selection: validation
  validation_every: 50      # [episodes]
  validation_episodes: 20   # [episodes]
