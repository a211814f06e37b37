# Camera sensing (config/camera_sensing.yaml) with the first 150 training episodes acted by the heuristic with
# search (the 15-degree heuristic steering by the camera's goal, turning left until it is first seen) and learned
# from, as the generalising training's demonstrations (config/generalising.yaml): whether a policy that starts
# from a search that works takes fewer steps and misses less on the terrains it was not trained on.
# scripts/run.sh --overrides config/camera_sensing_demonstrations.yaml; evaluate its models with this file or
# camera_sensing.yaml.
camera:
  enabled: true
task:
  goal_sensing: camera
training:
  demonstration_episodes: 150   # about 3,000 transitions on mud [episodes]
  demonstrator: heuristic
