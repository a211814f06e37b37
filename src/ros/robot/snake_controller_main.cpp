// snake_controller: see include/snake_ddqn/ros/robot/controller_node.h.
#include "snake_ddqn/ros/robot/controller_node.h"

int main(int argc, char** argv)
{
  // Our own SIGINT handler ends the node between callbacks.
  ros::init(argc, argv, "snake_controller", ros::init_options::NoSigintHandler);
  const int code = snake_ddqn::runControllerNode();
  ros::shutdown();
  return code;
}
