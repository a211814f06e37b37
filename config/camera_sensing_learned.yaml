# Camera sensing with the learned goal detector (models/goal_detector.pt) instead of the colour one: an override
# file over config/camera_sensing.yaml (snake_train / snake_evaluate / bench_physics --overrides, the nodes'
# overrides). Only programs linked with the agent layer run it (docs/vision.md).
camera:
  enabled: true
task:
  goal_sensing: camera
  camera_sensing:
    detector: learned       # colour (the default) or learned
    detector_weights: ""    # "": the package's models/goal_detector.pt
