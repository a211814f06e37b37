# The camera on, for goal_detector.test: short actions (camera_on.yaml's), few steps, episodes whose goal starts
# in view for the heuristic to keep there. Loaded over evaluate_node's configuration as evaluate.launch's
# overrides file; goal_detector_node reads its camera section (the mount) too.
terrain: default
publish_rate: 200.0
wait_for_subscribers: 20.0
gaits:
  action_duration: 0.25
  transition_time: 0.1
training:
  max_episode_steps: 4
camera:
  enabled: true
