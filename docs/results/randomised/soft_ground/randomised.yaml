# Domain randomisation of the training terrain: an override file (snake_train --overrides, train.launch
# overrides:=, scripts/run.sh --randomise). Every training episode's ground is the run's terrain (train on
# `default` with this file) with each parameter below drawn uniformly from [min, max], from the episode's
# seed (its own stream: the starts and goals are those of the fixed-terrain run). episodes.csv logs every
# episode's terrain (columns terrain_<parameter>). Any parameter of terrains.yaml may be ranged.
#
# The ranges cover the paper's hard floors (friction 0.35 - 0.8, along-body anisotropy 0.05 - 0.17,
# sideways 0.6 - 1.0) and beyond them where the gaits differ most (along-body drag up to 0.3, sideways
# grip down to 0.5), and a medium's drag as mud's; half the episodes on soft ground (mud's contact: the body
# sinks in, which changes how the gaits advance), the other half rigid like `default`. Held out: friction below
# 0.3 (the sweep's 0.2 row).
terrain_randomisation:
  ranges:
    friction: [0.3, 0.8]           # [1]
    anisotropy_along: [0.05, 0.3]  # [1]
    anisotropy_side: [0.5, 1.0]    # [1]
    linear_damping: [0.0, 1.0]     # [1/s]
    angular_damping: [0.0, 1.0]    # [1/s]
  soft_ground:
    share: 0.5                 # of the episodes [1]
    contact_stiffness: 3000.0  # mud's [N/m]
    contact_damping: 100.0     # mud's [N s/m]
