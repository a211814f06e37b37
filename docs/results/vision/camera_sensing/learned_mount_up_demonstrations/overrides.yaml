# The learned detector with the camera mounted 20 deg up (../learned_mount_up/overrides.yaml) and the
# demonstrations with best.pt by validation (config/camera_sensing_demonstrations.yaml), in one file:
# scripts/run.sh --overrides docs/results/vision/camera_sensing/learned_mount_up_demonstrations/overrides.yaml
camera:
  enabled: true
  mount:
    pitch: -20.0   # [deg], positive down
task:
  goal_sensing: camera
  camera_sensing:
    detector: learned
    detector_weights: ""    # "": the package's models/goal_detector.pt
training:
  demonstration_episodes: 150
  demonstrator: heuristic
  model_selection: validation
