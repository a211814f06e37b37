# The physics model of the paper's reproduction until the 120 Hz model became the default: 240 Hz, servo
# kp 0.5 (the same 8.3 ms time constant), no momentum correction, serpentine yaw offsets +-0.25 rad.
# Everything else as in config/snake.yaml and config/gaits.yaml. Select it with `--model box_240hz`
# (snake_train, snake_probe, gait_tuner, bench_*), the `model` launch argument or the `model` parameter;
# it reproduces the results in docs/results/box_240hz/.
snake:
  physics:
    time_step: 0.004166666666666667  # [s] (240 Hz)
    momentum_correction: false
  body:
    motor_position_gain: 0.5         # [1]
gaits:
  gaits:
    left_serpentine:
      yaw: {offset: 0.25}            # [rad]
    right_serpentine:
      yaw: {offset: -0.25}           # [rad]
