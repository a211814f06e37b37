# The snake robot and its physics world (snake_ddqn::SnakeConfig). Units in brackets.
physics:
  time_step: 0.004166666666666667  # fixed physics step [s] (240 Hz)
  solver_iterations: 10            # constraint solver iterations per step [1]
  gravity: 9.81                    # [m/s^2]
  max_link_speed: 20.0             # a link faster than this means the simulation blew up [m/s]
body:
  link_count: 11                   # head + 9 body links + tail; 10 actuated joints [1]
  link_length: 0.10                # [m]
  link_width: 0.06                 # [m]
  link_height: 0.06                # [m]
  link_mass: 0.2                   # [kg]
  joint_limit: 1.2                 # |angle| of every joint [rad]
  motor_torque_limit: 2.0          # [N m]
  motor_position_gain: 1.0         # Bullet joint motor kp [1]
  motor_velocity_gain: 0.1         # Bullet joint motor kd [1]
  motor_max_velocity: 6.0          # [rad/s]
  first_joint_is_pitch: true       # joint 0 (at the head) pitch, then yaw, pitch, ... alternating
