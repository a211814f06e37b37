# The default physics model: config/snake.yaml and config/gaits.yaml as shipped (120 Hz, servo kp 1.0,
# momentum correction, serpentine yaw offsets +-0.22 rad). Nothing to override; this file exists so that
# both models can be named the same way (`--model box_120hz`, `--model box_240hz`).
{}
