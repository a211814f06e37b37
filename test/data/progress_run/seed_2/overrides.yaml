agent:
  target: double_dqn
  epsilon_decay_steps: 6000
training:
  seed: 2
  episodes: 200
