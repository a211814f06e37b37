#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
namespace
{
TerrainConfig terrainFromYaml(ConfigReader reader, const std::string& name)
{
  TerrainConfig t;
  t.name = name;
  t.friction = reader.getDouble("friction", t.friction, 0.0, 10.0);
  t.anisotropy_along = reader.getDouble("anisotropy_along", t.anisotropy_along, 0.0, 1.0);
  t.anisotropy_side = reader.getDouble("anisotropy_side", t.anisotropy_side, 0.0, 10.0);
  t.rolling_friction = reader.getDouble("rolling_friction", t.rolling_friction, 0.0, 1.0);
  t.spinning_friction = reader.getDouble("spinning_friction", t.spinning_friction, 0.0, 1.0);
  t.restitution = reader.getDouble("restitution", t.restitution, 0.0, 1.0);
  t.linear_damping = reader.getDouble("linear_damping", t.linear_damping, 0.0, 100.0);
  t.angular_damping = reader.getDouble("angular_damping", t.angular_damping, 0.0, 100.0);
  t.contact_stiffness = reader.getDouble("contact_stiffness", t.contact_stiffness, 0.0, 1e9);
  t.contact_damping = reader.getDouble("contact_damping", t.contact_damping, 0.0, 1e7);
  if ((t.contact_stiffness > 0.0) != (t.contact_damping > 0.0))
    reader.fail("contact_damping", std::to_string(t.contact_damping),
                "a positive value exactly when contact_stiffness is positive (both 0 = rigid ground)");
  reader.finish();
  return t;
}
}  // namespace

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
  std::string known;
  for (const auto& n : order_)
    known += (known.empty() ? "" : ", ") + n;
  const std::string near = closestMatch(name, order_);
  throw ConfigError(source_ + ": unknown terrain '" + name + "': expected one of " + known +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::vector<std::string> TerrainLibrary::names() const
{
  return order_;
}

}  // namespace snake_ddqn
