# Camera sensing (config/camera_sensing.yaml) trained on drawn terrains: scripts/run.sh --train-terrain default
# --randomise config/randomised.yaml --overrides config/camera_sensing_randomised.yaml. best.pt by validation (20
# greedy episodes on drawn terrains every 25): the paper's highest training reward picks a lucky episode when the
# terrain changes every episode (config/generalising.yaml). Evaluate its models with this file or camera_sensing.yaml.
camera:
  enabled: true
task:
  goal_sensing: camera
training:
  model_selection: validation
