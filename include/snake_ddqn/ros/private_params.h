// Reads a node's private rosparam namespace as YAML, and the package's default file locations.
#ifndef SNAKE_DDQN_ROS_PRIVATE_PARAMS_H
#define SNAKE_DDQN_ROS_PRIVATE_PARAMS_H

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "snake_ddqn/ros/node_params.h"

namespace snake_ddqn
{
/// Every parameter under the private namespace of `private_nh` (a NodeHandle of "~") as one YAML mapping
/// (null when there are none). Throws ConfigError for values that have no YAML form.
YAML::Node readPrivateParams(const ros::NodeHandle& private_nh);

/// <package>/config and <package>/models/best.pt, found with ros::package::getPath("snake_ddqn") (the
/// source directory this was built from if the package is not on ROS_PACKAGE_PATH).
NodeDefaults packageDefaults();

/// Waits up to `timeout_s` [s wall] until `publisher` has a connected subscriber or the node should stop.
/// Returns true if a subscriber is connected.
bool waitForSubscriber(const ros::Publisher& publisher, double timeout_s);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_PRIVATE_PARAMS_H
