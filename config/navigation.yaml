# The map of what the snake has seen and the global plan over it (snake_ddqn::NavigationConfig,
# docs/navigation.md). Log-odds are ln(p / (1 - p)) of a cell being occupied; 0 is unknown. A run's
# `navigation` section: overrides merge over this file (config/planner.yaml switches it on).
enabled: false             # steer beta (Eq. 8) and the reward's beta term by the plan's lookahead point; off: the goal
mapping:
  resolution: 0.05         # side of a cell [m]
  origin_x: -4.0           # the grid's lower-left corner in the world frame [m]
  origin_y: -3.0           # [m]
  length: 8.0              # along x [m]: the 6 x 4 m arena, its walls and a margin
  width: 6.0               # along y [m]
  hit_log_odds: 0.85       # added to the cell where a ray ends on an obstacle (p = 0.7): occupied at once
  miss_log_odds: -0.4      # added to each cell a ray passed (p = 0.4): free at once; each cell once per scan
  min_log_odds: -1.0       # clamp: a cell seen free many times turns occupied after 2 hits
  max_log_odds: 2.0        # clamp: a cell an obstacle has left turns free again after 6 misses
  occupied_log_odds: 0.5   # at or above: occupied
  free_log_odds: -0.3      # at or below: free; in between (and never seen): unknown
planner:
  half_width: 0.03         # the snake's half width [m] (snake.yaml: link_width 0.06)
  sway: 0.15               # its serpentine gaits sway this far to either side of their path [m]
  turn_radius: 0.75        # the tightest circle it turns on, no reverse (obstacles.yaml: 0.7-0.8 m) [m]
  step_length: 0.25        # one motion primitive: a straight or an arc of turn_radius [m]
  position_bin: 0.1        # the search's bins in x and y [m]
  heading_bins: 72         # ... and over 360 deg of heading (5 deg) [1]
  goal_tolerance: 0.2      # a plan ends within this of the goal [m]
  max_expansions: 20000    # the search gives up after this many expanded states, never after a time [1]
  lookahead: 1.0           # the local goal lies this far along the plan ahead of the head [m]
following:                 # how the task follows the plan (snake_ddqn::FollowingConfig)
  replan_distance: 0.3     # plan again when the head is this far off the plan, or the occupied cells changed [m]
  no_progress_actions: 10  # a recovery after this many actions without the way left along the plan shrinking... [1]
  min_progress: 0.1        # ... by this below its best [m]
  recovery_actions: 3      # a recovery steers to the side the scan sees more room on for this many actions [1]
