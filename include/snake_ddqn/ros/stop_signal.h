// A stop request from SIGINT / SIGTERM that long-running nodes poll, so that they can finish cleanly
// (write their checkpoint or CSV) instead of dying inside roscpp's default handler.
#ifndef SNAKE_DDQN_ROS_STOP_SIGNAL_H
#define SNAKE_DDQN_ROS_STOP_SIGNAL_H

namespace snake_ddqn
{
/// Installs handlers for SIGINT and SIGTERM that set the stop request. A second signal of either kind
/// ends the process at once with the default action. Use with ros::init_options::NoSigintHandler.
void installStopSignalHandlers();
/// True once a handled signal arrived (async-signal-safe flag).
bool stopSignalReceived();
/// True when the node should stop: a signal arrived or roscpp is shutting down (rosnode kill, master gone).
bool nodeShouldStop();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_STOP_SIGNAL_H
