// Converts rosparam values (XmlRpc) to YAML, so that parameters go through the same validated fromYaml path
// as the shipped config files.
#ifndef SNAKE_DDQN_ROS_XMLRPC_YAML_H
#define SNAKE_DDQN_ROS_XMLRPC_YAML_H

#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "snake_ddqn/common/config_reader.h"  // doubleToYamlText

namespace snake_ddqn
{
/// The YAML node holding the same data as `value`:
/// - int -> an integer scalar ("3"); double -> a scalar that always reads as a double ("3.0", "0.1",
///   "1e-07"), so ConfigReader::getInt still rejects 3.0 where an integer is expected, while getDouble
///   accepts both. A double that is an exact integer beyond the 32-bit XmlRpc int range (rosparam's only way
///   to hold it) becomes an integer scalar.
/// - bool -> "true" / "false"; string -> a scalar of the same text; array -> sequence; struct -> mapping.
/// - An invalid (unset) value -> a null node.
/// Date-time and base64 values throw ConfigError naming `path` (e.g. "/train_node/agent/gamma").
YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value, const std::string& path);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_XMLRPC_YAML_H
