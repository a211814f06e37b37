# Once per evaluation episode (snake_ddqn evaluate_node, topic evaluation/episode).
std_msgs/Header header
string terrain
string policy            # checkpoint | heuristic | avoider | random
uint32 episode           # 1-based
uint64 seed              # the seed of this episode's reset (the same for every policy)
bool reached_goal
bool failed              # the physics blew up (counts as not reached)
uint32 steps
float64 reward
float64 sim_time         # simulated time of the episode [s]
float64 wall_time        # wall time of the episode [s]
float64 final_distance   # head to goal at the end [m]
uint32 collision_steps   # steps in which a link touched an obstacle
bool ended_by_contact    # ended by a contact (task terminate_on_contact): not reached
