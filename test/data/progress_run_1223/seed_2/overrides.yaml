agent:
  target: double_dqn
training:
  seed: 2
  episodes: 662
