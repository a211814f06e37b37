agent:
  target: double_dqn
  epsilon_decay_steps: 6000
training:
  seed: 3
  episodes: 200
  model_selection: validation
