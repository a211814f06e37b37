# Camera sensing with the detection two actions late (scripts/camera_sensing_results.sh --faults, docs/vision.md).
task:
  camera_sensing:
    latency: 2   # [actions]
