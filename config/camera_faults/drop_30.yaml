# Camera sensing with 30% of the frames' detections lost (the episode seed's stream): a lost detection counts as
# a frame without the goal, so the observation keeps the last bearing seen, its age one action more
# (scripts/camera_sensing_results.sh --faults, docs/vision.md).
task:
  camera_sensing:
    drop_probability: 0.3
