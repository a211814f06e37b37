# The camera on (an override file: snake_train / snake_evaluate / bench_physics --overrides, the nodes'
# overrides): one frame per action of camera.yaml's camera, the plant at every goal. config/camera.yaml holds
# the camera itself.
camera:
  enabled: true
