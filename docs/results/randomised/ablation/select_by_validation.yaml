training:
  step_log: false
  model_selection: validation
  validation_every: 25
  validation_episodes: 30
