// The nodes' stop condition: a SIGINT / SIGTERM (snake_ddqn/stop_signal.h) or roscpp shutting down.
#ifndef SNAKE_DDQN_ROS_STOP_SIGNAL_H
#define SNAKE_DDQN_ROS_STOP_SIGNAL_H

#include "snake_ddqn/common/stop_signal.h"

namespace snake_ddqn
{
/// True when the node should stop: a signal arrived or roscpp is shutting down (rosnode kill, master gone).
bool nodeShouldStop();
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_STOP_SIGNAL_H
