# The paper's task (snake_ddqn::TaskConfig): reach a random goal in an obstacle-free arena.
arena_length: 6.0         # along x; the arena spans [-3, 3] [m] (the paper's 4 x 6 m)
arena_width: 4.0          # along y; the arena spans [-2, 2] [m]
goal_radius: 1.0          # the head within this distance of the goal ends the episode (terminal) [m]
min_goal_distance: 2.0    # the goal is placed at least this far from the head at reset [m]
start_margin: 0.5         # start and goal at least this far inside the arena edge [m]
goal_reward: 100.0        # Eq. 12, terminal reward
beta_penalty_scale: 20.0  # Eq. 12: -1 - |beta / 20| otherwise, beta [deg]
# What the agent observes: paper (Eq. 10-11: the beta bin in all 6 rows of the 6 x 121 input) or history
# (rows 0-2 the beta bin; row 3 the head's advance towards the goal in the last step, 5 mm per column;
# row 4 the last action; row 5 the change of beta in the last step, 1 deg per column; snake_task.h).
observation: paper
