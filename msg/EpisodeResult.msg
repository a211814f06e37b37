# Once per evaluation episode (snake_ddqn evaluate_node, topic evaluation/episode).
std_msgs/Header header
string terrain
string policy
uint32 episode           # 1-based
bool reached_goal
uint32 steps
float64 reward
float64 sim_time         # simulated time of the episode [s]
float64 wall_time        # wall time of the episode [s]
