// The node's simulated clock: cumulative simulated time over every episode, optionally published on /clock.
#ifndef SNAKE_DDQN_ROS_SIM_CLOCK_H
#define SNAKE_DDQN_ROS_SIM_CLOCK_H

#include <ros/ros.h>

namespace snake_ddqn
{
/// Counts simulated time [s] from 0 at the node's start; it never goes back (an episode reset restarts the
/// world's time, not this one). With `publish` it is the ROS clock: every advance() publishes /clock
/// (rosgraph_msgs/Clock), and the node stamps its messages with it (not with ros::Time::now(), which under
/// /use_sim_time would lag behind by the round trip through its own /clock subscription).
class SimClock
{
public:
  /// With `publish`, advertises /clock and throws ConfigError if another node publishes /clock already
  /// (one clock source only).
  explicit SimClock(bool publish);
  SimClock(const SimClock&) = delete;
  SimClock& operator=(const SimClock&) = delete;

  /// Adds `dt_s` [s] (>= 0) of simulated time.
  void advance(double dt_s);
  /// The stamp of a message: this clock when it is the ROS clock, else ros::Time::now() (wall time, or another
  /// node's /clock under /use_sim_time).
  ros::Time stamp() const;
  double seconds() const { return seconds_; }
  bool publishing() const { return publish_; }

private:
  bool publish_;
  double seconds_ = 0.0;
  ros::Publisher clock_pub_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_SIM_CLOCK_H
