# Trains among random_blocking_moving layouts (random_blocking's six, three across the line, and two moving) and
# keeps as best.pt the checkpoint with the highest mean reward over 20 fixed validation episodes (every 50).
task:
  obstacles: random_blocking_moving
training:
  model_selection: validation
  validation_every: 50
  validation_episodes: 20
