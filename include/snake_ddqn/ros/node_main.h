// What the main of every node shares: parameters from the private namespace, the node built from them, its
// run, and the failures mapped to the exit codes of common/exit_codes.h.
#ifndef SNAKE_DDQN_ROS_NODE_MAIN_H
#define SNAKE_DDQN_ROS_NODE_MAIN_H

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <exception>
#include <functional>
#include <memory>
#include <string>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/private_params.h"
#include "snake_ddqn/ros/stop_signal.h"

namespace snake_ddqn
{
/// Runs a node after ros::init (NoSigintHandler): reads `Params` from the private namespace with
/// `read_params`, logs the values in effect once, constructs `Node(ros::NodeHandle(), params)` (topics are
/// relative to the node's namespace, so a launch file's ns moves them) and calls `run(node)`, which runs it
/// and logs its outcome. Returns kExitBadInput for a ConfigError before the node runs, kExitRuntimeFailure
/// for any other error, kExitSuccess otherwise (also after a SIGINT/SIGTERM stop). An async spinner serves the
/// node's services (RunControl) while `run` runs in this thread; it stops before the node is destroyed.
template <class Node, class Params>
int runNode(const std::string& node_name,
            Params (*read_params)(const YAML::Node&, const std::string&, const NodeDefaults&),
            const std::function<void(Node&)>& run)
{
  installStopSignalHandlers();
  ros::NodeHandle private_nh("~");
  std::unique_ptr<Node> node;
  try
  {
    const Params params = read_params(readPrivateParams(private_nh), private_nh.getNamespace(), packageDefaults());
    ROS_INFO("%s parameters in effect:\n%s", node_name.c_str(), params.describe().c_str());
    node = std::make_unique<Node>(ros::NodeHandle(), params);
  }
  catch (const ConfigError& e)
  {
    ROS_FATAL("%s", e.what());
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s could not start: %s", node_name.c_str(), e.what());
    return kExitRuntimeFailure;
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  try
  {
    run(*node);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s failed: %s", node_name.c_str(), e.what());
    spinner.stop();
    return kExitRuntimeFailure;
  }
  spinner.stop();
  return kExitSuccess;
}

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_NODE_MAIN_H
