#include "snake_ddqn/ros/xmlrpc_yaml.h"

#include <cmath>
#include <limits>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value, const std::string& path)
{
  switch (value.getType())
  {
    case XmlRpc::XmlRpcValue::TypeInvalid:
      return YAML::Node(YAML::NodeType::Null);
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(static_cast<const bool&>(value)) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<const int&>(value)));
    case XmlRpc::XmlRpcValue::TypeDouble:
    {
      const double number = static_cast<const double&>(value);
      const double int_max = static_cast<double>(std::numeric_limits<int>::max());
      // 2^63 is exactly representable; anything below it in magnitude fits a long long.
      if (std::isfinite(number) && std::abs(number) > int_max && std::abs(number) < 9.2233720368547758e18 &&
          std::floor(number) == number)
        return YAML::Node(std::to_string(static_cast<long long>(number)));
      return YAML::Node(doubleToYamlText(number));
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<const std::string&>(value));
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      YAML::Node sequence(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i)
        sequence.push_back(xmlRpcToYaml(value[i], path + "[" + std::to_string(i) + "]"));
      return sequence;
    }
    case XmlRpc::XmlRpcValue::TypeStruct:
    {
      YAML::Node mapping(YAML::NodeType::Map);
      for (auto it = value.begin(); it != value.end(); ++it)
        mapping[it->first] = xmlRpcToYaml(it->second, path + "/" + it->first);
      return mapping;
    }
    case XmlRpc::XmlRpcValue::TypeDateTime:
      throw ConfigError(path + ": a date-time value is not a valid parameter: expected a number, bool, string, "
                               "list or mapping");
    case XmlRpc::XmlRpcValue::TypeBase64:
      throw ConfigError(path + ": a binary (base64) value is not a valid parameter: expected a number, bool, "
                               "string, list or mapping");
  }
  throw ConfigError(path + ": unknown XmlRpc value type");
}

}  // namespace snake_ddqn
