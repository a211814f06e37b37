# A tiny run for the rostests, loaded into a node's private namespace like config/ddqn.yaml: a few episodes
# of a few short actions, a small network, a small replay memory. Everything else comes from config/*.yaml.
terrain: default
publish_rate: 200.0
wait_for_subscribers: 20.0
gaits:
  action_duration: 0.25
  transition_time: 0.1
agent:
  network: {conv_channels: 4, hidden_units: 8}
  min_replay_size: 4
  batch_size: 4
  replay_capacity: 200
  epsilon_decay_steps: 20
  target_update_episodes: 1
training:
  episodes: 3
  max_episode_steps: 4
  checkpoint_every: 1
  rolling_window: 2
