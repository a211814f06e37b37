# config/camera_sensing.yaml trained and evaluated with config/camera_faults/latency_1.yaml: the detection one
# action late in the loop
camera:
  enabled: true
task:
  goal_sensing: camera
  camera_sensing:
    latency: 1   # [actions]
