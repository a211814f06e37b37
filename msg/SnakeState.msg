# The snake's task state, stamped (snake_ddqn train_node and evaluate_node, topic snake/state). REP 103 units.
std_msgs/Header header      # frame_id: the world frame (~world_frame); stamp: simulated time under ~publish_clock
float64 beta                # angle from the head's heading to the goal [rad], in [-pi, pi], + = goal to the left
float64 head_yaw            # heading of the head in the world frame [rad]
geometry_msgs/Point goal    # the goal in the world frame [m]
float64 distance_to_goal    # head to goal [m]
uint8 state_bin             # the observation: beta's bin i in 0..120 (the network's input)
uint8 last_action           # the gait running: 0 rectilinear, 1 left serpentine, 2 right serpentine
