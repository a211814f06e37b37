agent:
  target: double_dqn
training:
  seed: 1
  episodes: 662
