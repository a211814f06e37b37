// The linear epsilon-greedy schedule of the paper: epsilon_i to epsilon_f over a number of steps, then flat.
#ifndef SNAKE_DDQN_RL_EPSILON_SCHEDULE_H
#define SNAKE_DDQN_RL_EPSILON_SCHEDULE_H

namespace snake_ddqn
{
/// epsilon(step) = initial + (final - initial) * min(1, s / decay_steps), with s = step rounded down to a
/// multiple of update_every (Table I: updated every step). `step` counts environment steps taken before
/// the action (0 for the first action of a run).
class EpsilonSchedule
{
public:
  /// Throws std::invalid_argument for values outside [0, 1], decay_steps < 1 or update_every < 1.
  EpsilonSchedule(double initial, double final_value, long long decay_steps, int update_every = 1);

  double value(long long step) const;

private:
  double initial_;
  double final_;
  long long decay_steps_;
  int update_every_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_EPSILON_SCHEDULE_H
