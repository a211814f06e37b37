#include "snake_ddqn/rl/training/epsilon_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace snake_ddqn
{
EpsilonSchedule::EpsilonSchedule(double initial, double final_value, long long decay_steps, int update_every)
  : initial_(initial), final_(final_value), decay_steps_(decay_steps), update_every_(update_every)
{
  if (!(initial >= 0.0 && initial <= 1.0) || !(final_value >= 0.0 && final_value <= 1.0))
    throw std::invalid_argument("EpsilonSchedule: epsilon values must lie in [0, 1]");
  if (decay_steps < 1 || update_every < 1)
    throw std::invalid_argument("EpsilonSchedule: decay_steps and update_every must be >= 1");
}

double EpsilonSchedule::value(long long step) const
{
  const long long s = std::max(0LL, step) / update_every_ * update_every_;
  if (s >= decay_steps_)
    return final_;
  const double fraction = static_cast<double>(s) / static_cast<double>(decay_steps_);
  return initial_ + (final_ - initial_) * fraction;
}

}  // namespace snake_ddqn
