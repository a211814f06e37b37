base_terrain: default
episodes: 50
seed: 2021
axes:
  friction:
    - 0.2
    - 0.35
    - 0.5
    - 0.65
    - 0.8
  anisotropy_along:
    - 0.05
    - 0.1
    - 0.15
    - 0.2
    - 0.3
  anisotropy_side:
    - 0.5
    - 1.0
base_terrain_definition:
  name: default
  friction: 0.6
  anisotropy_along: 0.1
  anisotropy_side: 1.0
  rolling_friction: 0.0
  spinning_friction: 0.0
  restitution: 0.0
  linear_damping: 0.0
  angular_damping: 0.0
  contact_stiffness: 0.0
  contact_damping: 0.0
checkpoint: results/randomised_soft/seed_1/train/best.pt
heuristic_threshold_deg: 15
run:
  config_dir: /work/main/.catkin_ws/src/snake_ddqn/config
  terrains_file: /work/main/.catkin_ws/src/snake_ddqn/config/terrains.yaml
  obstacles_file: /work/main/.catkin_ws/src/snake_ddqn/config/obstacles.yaml
  model_file: ""
  terrain: ""
  snake:
    physics:
      time_step: 0.008333333333333333
      solver_iterations: 5
      gravity: 9.81
      max_link_speed: 20.0
      momentum_correction: true
    body:
      link_count: 11
      link_length: 0.1
      link_width: 0.06
      link_height: 0.06
      link_mass: 0.2
      joint_limit: 1.2
      motor_torque_limit: 2.5
      motor_position_gain: 1.0
      motor_velocity_gain: 1.0
      motor_max_velocity: 6.0
      first_joint_is_pitch: true
  gaits:
    frequency: 1.0
    action_duration: 1.0
    transition_time: 0.5
    gaits:
      rectilinear:
        pitch:
          amplitude: 0.9
          offset: 0.0
          phase_lag: 1.2566
        yaw:
          amplitude: 0.0
          offset: 0.0
          phase_lag: -0.8
      left_serpentine:
        pitch:
          amplitude: 0.0
          offset: 0.0
          phase_lag: 1.2566
        yaw:
          amplitude: 0.6
          offset: 0.22
          phase_lag: -0.8
      right_serpentine:
        pitch:
          amplitude: 0.0
          offset: 0.0
          phase_lag: 1.2566
        yaw:
          amplitude: -0.6
          offset: -0.22
          phase_lag: -0.8
  task:
    arena_length: 6.0
    arena_width: 4.0
    goal_radius: 1.0
    min_goal_distance: 2.0
    start_margin: 0.5
    goal_reward: 100.0
    beta_penalty_scale: 20.0
    observation: history
    obstacles: none
    collision_penalty: 10.0
    terminate_on_contact: false
    map_start_jitter: 0.1
    map_heading_jitter: 10.0
    arena_walls: true
    range_sensor:
      rays: 121
      field_of_view: 360.0
      range_max: 2.0
  agent:
    network:
      conv_channels: 32
      kernel_size: 2
      stride: 2
      hidden_units: 64
      hidden_activation: relu
      output_activation: linear
    optimizer: adam
    gamma: 0.98
    learning_rate: 0.00025
    adam_beta1: 0.9
    adam_beta2: 0.999
    adam_epsilon: 1e-07
    epsilon_initial: 1.0
    epsilon_final: 0.1
    epsilon_decay_steps: 20000
    epsilon_update_every: 1
    target_update_episodes: 25
    min_replay_size: 500
    replay_capacity: 30000
    batch_size: 64
    gradient_steps_per_env_step: 1
    target: double_dqn
    loss: mse
    huber_delta: 1.0
    grad_clip_norm: 0.0
  training:
    episodes: 662
    max_total_steps: 0
    max_episode_steps: 100
    seed: 1
    checkpoint_every: 25
    rolling_window: 50
    output_dir: results/train
    step_log: true
    overlap_physics: false
    threads: 1
    interop_threads: 1
    model_selection: episode_reward
    validation_every: 25
    validation_episodes: 20
    validation_seed: 7
    demonstration_episodes: 0
    demonstrator: heuristic
  terrain_randomisation:
    ranges:
      {}
