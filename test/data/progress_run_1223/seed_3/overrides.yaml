agent:
  target: double_dqn
training:
  seed: 3
  episodes: 662
