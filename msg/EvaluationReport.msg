# Once at the end of an evaluation (snake_ddqn evaluate_node, topic evaluation/summary, latched): the row of
# <output_dir>/<terrain>_summary.csv (the paper's Table II for one terrain).
std_msgs/Header header
string terrain
string policy                # checkpoint | heuristic | avoider | random
uint32 episodes              # episodes run (fewer than asked when stopped early)
uint32 episodes_requested    # ~episodes
uint32 successes             # episodes that reached the goal
uint32 failures              # episodes ended by a physics blow-up
float64 efficiency           # successes / episodes [0..1]
float64 mean_reward
float64 mean_steps
float64 mean_success_steps   # over the successful episodes; NaN when none
float64 total_sim_time       # [s]
float64 total_wall_time      # [s]
float64 mean_collision_steps # steps with a link touching an obstacle, per episode
string summary_file          # the CSV file of the same row
