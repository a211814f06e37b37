// Limits how often something happens per second of wall time (display publishing). ROS-free.
#ifndef SNAKE_DDQN_ROS_WALL_THROTTLE_H
#define SNAKE_DDQN_ROS_WALL_THROTTLE_H

namespace snake_ddqn
{
/// Says yes at most `rate_hz` times per second of the clock it is given; rate 0 means never.
class WallThrottle
{
public:
  /// \param rate_hz maximum rate [Hz], >= 0 (0 = never)
  explicit WallThrottle(double rate_hz);
  /// True when at least 1 / rate_hz has passed since the last true (always true the first time).
  /// \param now_s a monotonic clock [s]
  bool ready(double now_s);
  /// The next ready() is true whatever the time (e.g. at an episode start).
  void force() { forced_ = true; }
  double rateHz() const { return rate_hz_; }

private:
  double rate_hz_;
  double period_s_;
  double last_s_ = 0.0;
  bool fired_ = false;
  bool forced_ = false;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_WALL_THROTTLE_H
