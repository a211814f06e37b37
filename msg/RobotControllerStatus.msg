# The robot controller's state (snake_ddqn snake_controller, topic controller/status, latched; one message per
# decision and per change of state). REP 103 units.
std_msgs/Header header      # frame_id: the world frame (~world_frame); stamp: the controller's ROS time
string state                # idle | active | succeeded | aborted | stopped
string reason               # why the joint targets hold ("" while active)
bool holding                # the joint targets are frozen where they were (every state but active)
geometry_msgs/Point goal    # the goal in the world frame [m]
float64 goal_tolerance      # the goal counts as reached within this distance of the head [m]
float64 distance_to_goal    # head to goal at the last decision [m]
float64 beta                # angle from the head's heading to the goal at the last decision [rad], + = to the left
string gait                 # the gait running: rectilinear | left_serpentine | right_serpentine
int32 last_action           # its index, 0..2 (-1: no decision yet)
int32 actions               # decisions taken for this goal
int32 late_decisions        # decisions whose pose arrived after their gait phase
int32 missed_decisions      # decisions skipped: their pose never came within an action
int32 limited_commands      # commands a joint or speed limit cut
# With the planner (the run's navigation section enabled; otherwise navigation is false and the rest zero):
bool navigation             # the controller steers by a plan over its map of the scans (snake/map, snake/plan)
geometry_msgs/Point local_goal  # where the last decision took its beta towards [m]: the plan's lookahead point,
                            # a recovery's point or, without a plan, the grid path's lookahead point or the goal
                            # itself (beta above stays the goal's)
int32 plans                 # searches for a plan during this goal (the first one included)
int32 fallback_actions      # decisions steered at the goal itself for want of a plan and a grid path
int32 recoveries            # recoveries started (no progress along the plan for a while)
int32 grid_path_actions     # decisions steered along the grid path for want of a plan the turning circle allows
