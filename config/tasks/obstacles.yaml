# The obstacle task as an override file (train.launch / evaluate.launch task:=obstacles, scripts/run.sh --task
# obstacles, snake_train / snake_evaluate --overrides): the state with the range sensor (task.yaml:
# observation obstacles) among crates, posts, planks and wall pieces, three of the six static ones across the
# straight line to the goal, and two moving ones (config/obstacles.yaml: random_walls_moving). A launch's map:=
# argument names another layout.
task:
  observation: obstacles
  # Uniform placement (random_static) rarely blocks the line: little to learn from. Among crates and posts only
  # (random_blocking) the policy never met a wall: wall_gap 89%, crossing 84%; with these 95% and 97%.
  obstacles: random_walls_moving
training:
  # best.pt: the highest mean reward of 20 greedy episodes every 50 (ddqn.yaml: validation_*), not the highest
  # single training episode's reward, which among random layouts favours a lucky, nearly empty one.
  model_selection: validation
  validation_every: 50      # [episodes]
  validation_episodes: 20   # [episodes]
