# The generalising training as an override file, with the terrain randomisation (scripts/run.sh --train-terrain
# default --randomise config/randomised.yaml --overrides config/generalising.yaml): the history observation
# (config/observation_history.yaml) and the first 150 episodes acted by the 15-degree heuristic and learned
# from (ddqn.yaml: demonstration_episodes), so that the policy starts from a strategy that works on every floor.
# Evaluate its models with overrides:=config/observation_history.yaml (or this file).
task:
  observation: history
training:
  demonstration_episodes: 150   # about 2,000 transitions, in the replay memory for the whole run [episodes]
  demonstrator: heuristic
