# The goal seen, not told (an override file: snake_train / snake_evaluate / bench_physics --overrides, the
# nodes' overrides): the camera of camera.yaml on, and the observation's beta from the goal detector on its
# frame after each action. The reward stays the simulator's (docs/vision.md).
camera:
  enabled: true
task:
  goal_sensing: camera
