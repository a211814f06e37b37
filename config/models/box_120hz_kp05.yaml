# The default 120 Hz model with softer servos: motor_position_gain 0.5 instead of 1.0, i.e. each servo asks
# for half the angle error back per step (a 16.7 ms time constant) instead of all of it within the next step.
# With kp 1.0 the rectilinear gait rocks the arched body about its long axis (the peak mean link roll of a
# 20 s run: median 7 deg on concrete, up to 12 deg in 100 runs and 21.5 deg in 500), and from one start,
# concrete --seed 3, the snake rolls onto its side at t = 3.75 s and crawls on at 0.05 m/s. With kp 0.5 the
# peak stays under 7.5 deg and no run stalls: not in the gait survey (5 terrains x 20 rectilinear starts and
# 5 per serpentine, test_gait_stalls) nor in 100 rectilinear starts per terrain. Rectilinear covers -7..+3 %
# of the default's distance, the serpentines turn -9..+5 %; same cost per step (docs/stall.md). Not the
# default: Table II, the figures, the shipped policies, the records and the gait and fidelity tables are the
# default model's. Select it with `--model box_120hz_kp05`, the `model` launch argument or the `model`
# parameter.
snake:
  body:
    motor_position_gain: 0.5         # [1]
