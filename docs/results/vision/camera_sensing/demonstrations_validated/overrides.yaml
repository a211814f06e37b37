# config/camera_sensing_demonstrations.yaml with best.pt by validation (20 greedy episodes on mud every 25, as
# config/generalising.yaml): with the paper's selection one seed kept a lucky episode at epsilon 0.54.
# scripts/run.sh --overrides docs/results/vision/camera_sensing/demonstrations_validated/overrides.yaml
camera:
  enabled: true
task:
  goal_sensing: camera
training:
  demonstration_episodes: 150
  demonstrator: heuristic
  model_selection: validation
