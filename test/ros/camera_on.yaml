# The camera on, for camera.test: tiny.yaml's short actions, the camera pitched 10 deg down (the URDF and TF
# carry the pitch). Loaded over the node's configuration as evaluate.launch's overrides file.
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
  mount:
    pitch: 10.0
