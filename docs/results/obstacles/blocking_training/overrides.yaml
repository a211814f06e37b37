# Trains among random_blocking layouts (three obstacles across the line every episode) and keeps as best.pt the
# checkpoint with the highest mean reward over 20 fixed validation episodes (every 50 episodes) instead of the
# highest single training episode's reward.
task:
  obstacles: random_blocking
training:
  model_selection: validation
  validation_every: 50
  validation_episodes: 20
