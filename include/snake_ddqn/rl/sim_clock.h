// An optional interface of environments that simulate time, so that the trainer can report simulated time
// without depending on a particular environment.
#ifndef SNAKE_DDQN_RL_SIM_CLOCK_H
#define SNAKE_DDQN_RL_SIM_CLOCK_H

namespace snake_ddqn
{
/// Implemented by environments with a simulated clock (SnakeTask).
class SimClock
{
public:
  virtual ~SimClock() = default;
  /// Simulated time since the last reset [s].
  virtual double simTime() const = 0;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_SIM_CLOCK_H
