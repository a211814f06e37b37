task:
  observation: obstacles
  obstacles: random_mixed_walls
training:
  model_selection: validation
  validation_every: 50
  validation_episodes: 20
  init_weights: /work/main/models/obstacles.pt
  seed: 3
  episodes: 1324
navigation:
  enabled: true
agent:
  epsilon_initial: 0.3
  target: double_dqn
