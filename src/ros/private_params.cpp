#include "snake_ddqn/ros/private_params.h"

#include <ros/package.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "snake_ddqn/ros/stop_signal.h"
#include "snake_ddqn/ros/xmlrpc_yaml.h"

namespace snake_ddqn
{
YAML::Node readPrivateParams(const ros::NodeHandle& private_nh)
{
  XmlRpc::XmlRpcValue value;
  // An empty namespace is not an error: every parameter then takes its default.
  if (!private_nh.getParam(private_nh.getNamespace(), value))
    return YAML::Node(YAML::NodeType::Null);
  return xmlRpcToYaml(value, private_nh.getNamespace());
}

NodeDefaults packageDefaults()
{
  std::string package = ros::package::getPath("snake_ddqn");
  if (package.empty())
    package = SNAKE_DDQN_PACKAGE_DIR;
  NodeDefaults defaults;
  defaults.config_dir = package + "/config";
  defaults.default_checkpoint = package + "/models/best.pt";
  defaults.models_dir = package + "/models";
  return defaults;
}

bool waitForSubscriber(const ros::Publisher& publisher, double timeout_s)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (publisher.getNumSubscribers() == 0 && ros::WallTime::now() < deadline && !nodeShouldStop())
    ros::WallDuration(0.01).sleep();
  return publisher.getNumSubscribers() > 0;
}

}  // namespace snake_ddqn
