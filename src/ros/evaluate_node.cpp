// evaluate_node: episodes of a fixed policy on one terrain, as in the paper's Table II
// (see snake_ddqn::EvaluationNode).
#include <ros/ros.h>

#include "snake_ddqn/ros/evaluation_node.h"

int main(int argc, char** argv)
{
  // Our own SIGINT handler lets a Ctrl-C end the evaluation between episodes and still write the CSV.
  ros::init(argc, argv, "evaluate_node", ros::init_options::NoSigintHandler);
  const int code = snake_ddqn::runEvaluateNode();
  ros::shutdown();
  return code;
}
