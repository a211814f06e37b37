# Camera sensing (config/camera_sensing.yaml) with the first 150 training episodes acted by the heuristic with
# search (the 15-degree heuristic steering by the camera's goal, turning left until it is first seen) and learned
# from, as the generalising training's demonstrations (config/generalising.yaml), and best.pt by validation (20
# greedy episodes on the training terrain every 25): with the paper's selection one seed of three kept a lucky
# episode at epsilon 0.54 (docs/results/vision/camera_sensing/README.md#with-demonstrations).
# scripts/run.sh --overrides config/camera_sensing_demonstrations.yaml; evaluate its models with this file or
# camera_sensing.yaml.
camera:
  enabled: true
task:
  goal_sensing: camera
training:
  demonstration_episodes: 150   # about 3,000 transitions on mud [episodes]
  demonstrator: heuristic
  model_selection: validation
