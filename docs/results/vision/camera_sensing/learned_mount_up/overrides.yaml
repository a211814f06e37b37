# config/camera_sensing_learned.yaml with the camera mounted 20 deg up (camera.yaml: mount pitch, positive down):
# a rectilinear action ends with the head about 37 deg nose down, and a level camera then sees the plant cut by
# the image's top. scripts/run.sh --overrides docs/results/vision/camera_sensing/learned_mount_up/overrides.yaml
camera:
  enabled: true
  mount:
    pitch: -20.0   # [deg]
task:
  goal_sensing: camera
  camera_sensing:
    detector: learned
    detector_weights: ""    # "": the package's models/goal_detector.pt
