# A lab's faults together, for snake_robot_sim's ~faults (docs/robot.md): motion capture with 2 cm and
# 3 deg of noise (standard deviations), 100 ms late, 10% of its poses lost; commands reaching the servos
# 50 ms after they leave the controller.
pose_noise_position: 0.02   # [m]
pose_noise_yaw: 0.05236     # [rad], 3 deg
pose_latency: 0.1           # [s]
pose_drop_rate: 0.1
command_latency: 0.05       # [s]
seed: 1
