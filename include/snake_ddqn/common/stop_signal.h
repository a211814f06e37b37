// A stop request from SIGINT / SIGTERM that long-running programs poll, so that they can finish cleanly
// (write their checkpoint or CSV) instead of dying in the middle of a write. ROS-free: the nodes and
// snake_train share it.
#ifndef SNAKE_DDQN_COMMON_STOP_SIGNAL_H
#define SNAKE_DDQN_COMMON_STOP_SIGNAL_H

namespace snake_ddqn
{
/// Installs handlers for SIGINT and SIGTERM that set the stop request. A second signal of either kind
/// ends the process at once with the default action. In a node, use with ros::init_options::NoSigintHandler.
void installStopSignalHandlers();
/// True once a handled signal arrived (async-signal-safe flag).
bool stopSignalReceived();
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_STOP_SIGNAL_H
