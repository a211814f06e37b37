# The snake robot and its physics world (snake_ddqn::SnakeConfig). Units in brackets.
physics:
  time_step: 0.008333333333333333  # fixed physics step [s] (120 Hz: half the cost of 240 Hz, the floor
                                   # for these servos, see motor_position_gain; bench/physics_exploration.md)
  solver_iterations: 5             # constraint solver iterations per step [1]; at 120 Hz 3 or 4 stall
                                   # rectilinear on the smooth floors, 10 gives the same gaits as 5
  gravity: 9.81                    # [m/s^2]
  max_link_speed: 20.0             # a link faster than this means the simulation blew up [m/s]
                                   # (crawling links move < 1 m/s)
  momentum_correction: true        # remove the momentum Bullet's first-order integration adds while
                                   # contacts change (without it a frictionless snake creeps 1-2 cm/s)
body:
  link_count: 11                   # head + 9 body links + tail; 10 actuated joints [1]
  link_length: 0.10                # [m]
  link_width: 0.06                 # [m]
  link_height: 0.06                # [m]
  link_mass: 0.2                   # [kg]; 2.2 kg in all, like a 10-module hobby-servo snake
  joint_limit: 1.2                 # |angle| of every joint [rad]; servo targets are clamped to it
  motor_torque_limit: 2.5          # [N m], a mid-size servo (e.g. Dynamixel MX-28: 2.5 N m stall);
                                   # lifting the vertical wave of rectilinear needs about this much
  motor_position_gain: 1.0         # Bullet joint motor kp [1]: fraction of the angle error corrected
                                   # per step (1.0 at 120 Hz: time constant one step = 8.3 ms; keep
                                   # kp x rate = 120 /s when changing time_step)
  motor_velocity_gain: 1.0         # Bullet joint motor kd [1]: 1 = follow the feed-forward velocity
  motor_max_velocity: 6.0          # [rad/s] (the gaits need at most 2 pi f A = 5.7 rad/s)
  first_joint_is_pitch: true       # joint 0 (at the head) pitch, then yaw, pitch, ... alternating
