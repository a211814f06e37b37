# The generalising training as an override file, with the terrain randomisation (scripts/run.sh --train-terrain
# default --randomise config/randomised.yaml --overrides config/generalising.yaml): the history observation
# (config/observation_history.yaml) and the first 150 episodes acted by the 15-degree heuristic and learned
# from (ddqn.yaml: demonstration_episodes), so that the policy starts from a strategy that works on every floor;
# best.pt by validation: with the paper's selection one seed kept the first own episode after the
# demonstrations (epsilon 0.89, 5 lucky steps, reward 90.8, never beaten), a net that reached 10-20%.
# Evaluate its models with overrides:=config/observation_history.yaml (or this file).
task:
  observation: history
training:
  demonstration_episodes: 150   # about 2,000 transitions, in the replay memory for the whole run [episodes]
  demonstrator: heuristic
  model_selection: validation   # 20 greedy episodes on drawn terrains every 25 (ddqn.yaml: validation_*)
