// snake_robot_sim: see include/snake_ddqn/ros/robot/robot_sim_node.h.
#include "snake_ddqn/ros/robot/robot_sim_node.h"

int main(int argc, char** argv)
{
  // Our own SIGINT handler ends the node between callbacks.
  ros::init(argc, argv, "snake_robot_sim", ros::init_options::NoSigintHandler);
  const int code = snake_ddqn::runRobotSimNode();
  ros::shutdown();
  return code;
}
