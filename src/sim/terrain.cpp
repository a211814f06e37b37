#include "snake_ddqn/sim/terrain.h"

#include <algorithm>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{
const FieldTable<TerrainConfig>& terrainFields()
{
  using T = TerrainConfig;
  static const FieldTable<T> table = {
    field("friction", &T::friction, 0.0, 10.0, "", "Coulomb friction between ground and belly"),
    field("anisotropy_along", &T::anisotropy_along, 0.0, 1.0, "", "friction scale along the body"),
    field("anisotropy_side", &T::anisotropy_side, 0.0, 10.0, "", "friction scale sideways"),
    field("rolling_friction", &T::rolling_friction, 0.0, 1.0, "m", "Bullet rolling friction"),
    field("spinning_friction", &T::spinning_friction, 0.0, 1.0, "m", "Bullet spinning friction"),
    field("restitution", &T::restitution, 0.0, 1.0, "", "bounce"),
    field("linear_damping", &T::linear_damping, 0.0, 100.0, "1/s", "viscous drag of the medium (mud)"),
    field("angular_damping", &T::angular_damping, 0.0, 100.0, "1/s", "viscous drag of the medium"),
    field("contact_stiffness", &T::contact_stiffness, 0.0, 1e9, "N/m", "0 = rigid; else soft ground"),
    field("contact_damping", &T::contact_damping, 0.0, 1e7, "N s/m", "positive exactly with contact_stiffness"),
  };
  return table;
}

const char* const kSoftContactRule = "a positive value exactly when contact_stiffness is positive (both 0 = rigid ground)";

TerrainConfig terrainFromYaml(ConfigReader reader, const std::string& name)
{
  TerrainConfig t;
  t.name = name;
  readFields(reader, terrainFields(), t);
  if ((t.contact_stiffness > 0.0) != (t.contact_damping > 0.0))
    reader.fail("contact_damping", doubleToYamlText(t.contact_damping), kSoftContactRule);
  reader.finish();
  return t;
}

/// The table's member of parameter `name` (every row is a double).
double TerrainConfig::*terrainMember(const std::string& name)
{
  for (const ConfigField<TerrainConfig>& f : terrainFields())
    if (f.key == name)
      return std::get<double TerrainConfig::*>(f.member);
  requireTerrainParameter(name, "terrain");
  return nullptr;  // not reached: requireTerrainParameter threw
}
}  // namespace

const std::vector<std::string>& terrainParameterNames()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> keys;
    for (const ConfigField<TerrainConfig>& f : terrainFields())
      keys.push_back(f.key);
    return keys;
  }();
  return names;
}

void requireTerrainParameter(const std::string& name, const std::string& context)
{
  const std::vector<std::string>& names = terrainParameterNames();
  if (std::find(names.begin(), names.end(), name) != names.end())
    return;
  throw unknownNameError(context, "terrain parameter", name, names);
}

double terrainParameter(const TerrainConfig& terrain, const std::string& name)
{
  return terrain.*terrainMember(name);
}

void setTerrainParameter(TerrainConfig& terrain, const std::string& name, double value)
{
  terrain.*terrainMember(name) = value;
}

std::vector<double> terrainParameterValues(const TerrainConfig& terrain)
{
  std::vector<double> values;
  for (const ConfigField<TerrainConfig>& f : terrainFields())
    values.push_back(terrain.*std::get<double TerrainConfig::*>(f.member));
  return values;
}

void validateTerrain(const TerrainConfig& terrain, const std::string& context)
{
  checkFields(context, terrainFields(), terrain);
  if ((terrain.contact_stiffness > 0.0) != (terrain.contact_damping > 0.0))
    throw ConfigError(context + ": key 'contact_damping': value '" + doubleToYamlText(terrain.contact_damping) +
                      "' is invalid: expected " + kSoftContactRule);
}

YAML::Node terrainToYaml(const TerrainConfig& terrain)
{
  YAML::Node node(YAML::NodeType::Map);
  node["name"] = terrain.name;
  const YAML::Node fields = fieldsToYaml(terrainFields(), terrain);
  for (auto it = fields.begin(); it != fields.end(); ++it)
    node[it->first.Scalar()] = it->second;
  return node;
}

TerrainLibrary TerrainLibrary::fromYaml(const YAML::Node& root, const std::string& source)
{
  TerrainLibrary library;
  library.source_ = source;
  ConfigReader top(root, source);
  ConfigReader terrains = top.child("terrains");
  for (const auto& name : terrains.keys())
  {
    if (name.empty())
      throw ConfigError(source + ": terrains: a terrain with an empty name");
    library.terrains_[name] = terrainFromYaml(terrains.child(name), name);
    library.order_.push_back(name);
  }
  top.finish();
  if (library.order_.empty())
    throw ConfigError(source + ": key 'terrains': no terrain defined: expected a mapping of terrain names to "
                               "contact parameters");
  return library;
}

TerrainLibrary TerrainLibrary::load(const std::string& path)
{
  return fromYaml(loadYamlFile(path), path);
}

const TerrainConfig& TerrainLibrary::get(const std::string& name) const
{
  const auto it = terrains_.find(name);
  if (it != terrains_.end())
    return it->second;
  throw unknownNameError(source_, "terrain", name, order_);
}

std::vector<std::string> TerrainLibrary::names() const
{
  return order_;
}

}  // namespace snake_ddqn
