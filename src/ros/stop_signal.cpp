#include "snake_ddqn/ros/stop_signal.h"

#include <ros/ros.h>

namespace snake_ddqn
{
bool nodeShouldStop()
{
  return stopSignalReceived() || !ros::ok();
}
}  // namespace snake_ddqn
