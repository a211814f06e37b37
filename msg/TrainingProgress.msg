# Once per training episode (snake_ddqn train_node, topic training/progress).
std_msgs/Header header
string terrain              # the training terrain (~terrain)
uint32 episode              # episodes finished so far (1-based)
uint64 total_steps          # environment steps so far
float64 epsilon             # exploration rate after this episode
float64 episode_reward      # sum of rewards of this episode
uint32 episode_steps        # steps of this episode
bool reached_goal           # terminated within the goal radius (1 m) of the goal
bool failed                 # ended because the physics blew up
bool interrupted            # cut short by a stop request (Ctrl-C)
bool new_best               # highest episode reward so far: best.pt was written
float64 mean_loss           # mean TD loss of this episode's gradient steps (NaN if none)
float64 mean_max_q          # mean over steps of max_a Q(s, a) of the online net
float64 rolling_mean_reward # over the last rolling_window episodes
float64 rolling_mean_steps  # over the last rolling_window episodes
uint32 rolling_window       # episodes in the rolling means
float64 episode_wall_time   # wall time of this episode [s]
float64 episode_sim_time    # simulated time of this episode [s]
float64 wall_time           # since training started (over resumes) [s]
float64 sim_time            # simulated time since training started (over resumes) [s]
