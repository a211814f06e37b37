# The paper's task (snake_ddqn::TaskConfig): reach a random goal in an obstacle-free arena.
arena_length: 6.0         # along x; the arena spans [-3, 3] [m] (the paper's 4 x 6 m)
arena_width: 4.0          # along y; the arena spans [-2, 2] [m]
goal_radius: 1.0          # the head within this distance of the goal ends the episode (terminal) [m]
min_goal_distance: 2.0    # the goal is placed at least this far from the head at reset [m]
start_margin: 0.5         # start and goal at least this far inside the arena edge [m]
goal_reward: 100.0        # Eq. 12, terminal reward
beta_penalty_scale: 20.0  # Eq. 12: -1 - |beta / 20| otherwise, beta [deg]
