// train_node: Double-DQN training of the snake on one terrain (see snake_ddqn::TrainingNode).
#include <ros/ros.h>

#include "snake_ddqn/ros/training_node.h"

int main(int argc, char** argv)
{
  // Our own SIGINT handler lets a Ctrl-C finish the current step and write latest.pt.
  ros::init(argc, argv, "train_node", ros::init_options::NoSigintHandler);
  const int code = snake_ddqn::runTrainNode();
  ros::shutdown();
  return code;
}
