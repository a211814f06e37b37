agent:
  target: double_dqn
  epsilon_decay_steps: 6000
training:
  seed: 1
  episodes: 200
