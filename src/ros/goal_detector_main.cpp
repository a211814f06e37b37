// goal_detector_node: see include/snake_ddqn/ros/goal_detector_node.h.
#include "snake_ddqn/ros/goal_detector_node.h"

int main(int argc, char** argv)
{
  // Our own SIGINT handler ends the node between callbacks.
  ros::init(argc, argv, "goal_detector_node", ros::init_options::NoSigintHandler);
  const int code = snake_ddqn::runGoalDetectorNode();
  ros::shutdown();
  return code;
}
