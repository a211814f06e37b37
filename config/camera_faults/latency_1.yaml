# Camera sensing with the detection one action late: the observation after an action carries the detection of
# the frame taken after the action before (scripts/camera_sensing_results.sh --faults, docs/vision.md).
task:
  camera_sensing:
    latency: 1   # [actions]
