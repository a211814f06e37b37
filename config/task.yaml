# The paper's task (snake_ddqn::TaskConfig): reach a random goal in an obstacle-free arena.
arena_length: 6.0         # along x; the arena spans [-3, 3] [m] (the paper's 4 x 6 m)
arena_width: 4.0          # along y; the arena spans [-2, 2] [m]
goal_radius: 1.0          # the head within this distance of the goal ends the episode (terminal) [m]
min_goal_distance: 2.0    # the goal is placed at least this far from the head at reset [m]
start_margin: 0.5         # start and goal at least this far inside the arena edge [m]
goal_reward: 100.0        # Eq. 12, terminal reward
beta_penalty_scale: 20.0  # Eq. 12: -1 - |beta / 20| otherwise, beta [deg]
# What the agent observes: paper (Eq. 10-11: the beta bin in all 6 rows of the 6 x 121 input), history
# (rows 0-2 the beta bin; row 3 the head's advance towards the goal in the last step, 5 mm per column;
# row 4 the last action; row 5 the change of beta in the last step, 1 deg per column; snake_task.h) or
# obstacles (rows 0-2 the beta bin; rows 3-4 the range sensor's nearness by bearing, row 5 the last step's;
# obstacle_observation.h).
observation: paper

# Obstacles (none: the paper's empty arena). A layout of config/obstacles.yaml (or the file given by the
# obstacles_file parameter): random ones drawn from each episode's seed, or a named map with its own start
# and goal.
obstacles: none
collision_penalty: 10.0      # subtracted from a step's reward when a link touched an obstacle in it (the worst
                             # beta penalty of Eq. 12 is 10)
terminate_on_contact: false  # true: such a step also ends the episode, as a failure
map_start_jitter: 0.1        # a named map's start and goal move by up to this in x and y per episode [m]
map_heading_jitter: 10.0     # ... and its start heading by up to this [deg] (drawn from the episode's seed)
arena_walls: true            # with obstacles, four walls just outside the arena's edge (0.1 m thick, 0.3 m high):
                             # without them a policy went around a map's wall outside the arena
range_sensor:                # on the head's nose, horizontal (observation obstacles, the avoider, snake/scan)
  rays: 121                  # [1]: with 360 deg one ray per 3-degree bearing bin, like beta's
  field_of_view: 360.0       # [deg], centred on the heading
  range_max: 2.0             # a ray sees nothing beyond [m]
# Where the observation's beta comes from: simulator (the paper: Eq. 8 from the exact pose and goal) or camera
# (the goal detector on the head camera's frame after each action; needs camera.enabled, observation paper or
# obstacles and the planner off; the observation then also says how many actions ago the goal was last seen:
# docs/vision.md). config/camera_sensing.yaml switches it on.
goal_sensing: simulator
camera_sensing:              # used with goal_sensing camera
  latency: 0                 # the observation uses the detection of this many actions ago [actions]
  drop_probability: 0.0      # a frame's detection is lost with this probability [1] (the episode seed's stream)
  detector: colour           # colour, or learned (models/goal_detector.pt: config/camera_sensing_learned.yaml)
  detector_weights: ""       # the learned detector's weights; "": the package's models/goal_detector.pt
