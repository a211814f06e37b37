// Slows a simulation down to a chosen multiple of real time, so that a person can watch it. ROS-free.
#ifndef SNAKE_DDQN_ROS_REAL_TIME_PACER_H
#define SNAKE_DDQN_ROS_REAL_TIME_PACER_H

namespace snake_ddqn
{
/// Keeps simulated time <= real_time_factor * elapsed wall time. A factor of 0 never waits (as fast as
/// possible); 1 is real time; 2 twice as fast as real time. When the simulation falls behind (slower than
/// the factor) the pacer does not make up for it later by running fast: it waits from the current time on.
class RealTimePacer
{
public:
  /// \param real_time_factor simulated seconds per wall second, >= 0 (0 = no pacing)
  explicit RealTimePacer(double real_time_factor);
  /// Accounts for `sim_dt_s` more simulated time [s] at wall time `now_s` [s, monotonic] and returns how long
  /// the caller should sleep [s] (0 when no wait is needed).
  double advance(double sim_dt_s, double now_s);
  /// Forget the history (e.g. after a pause such as saving a checkpoint).
  void restart() { started_ = false; }
  double factor() const { return factor_; }

private:
  double factor_;
  bool started_ = false;
  double wall_origin_s_ = 0.0;  ///< wall time at which the simulated time `sim_s_` began
  double sim_s_ = 0.0;          ///< simulated time since wall_origin_s_
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_REAL_TIME_PACER_H
