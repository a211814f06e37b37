// Terrains as named sets of contact parameters, loaded from config/terrains.yaml or a user's own file.
#ifndef SNAKE_DDQN_SIM_TERRAIN_H
#define SNAKE_DDQN_SIM_TERRAIN_H

#include <map>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
/// Contact parameters of one ground surface.
struct TerrainConfig
{
  std::string name;
  double friction = 0.6;            ///< Coulomb friction coefficient between ground and belly [1]
  double anisotropy_along = 0.1;    ///< friction scale along the body (belly scales / passive wheels) [1]
  double anisotropy_side = 1.0;     ///< friction scale sideways [1]
  double rolling_friction = 0.0;    ///< [m]
  double spinning_friction = 0.0;   ///< [m]
  double restitution = 0.0;         ///< [1]
  double linear_damping = 0.0;      ///< viscous drag of the medium on every link (mud) [1/s]
  double angular_damping = 0.0;     ///< [1/s]
  double contact_stiffness = 0.0;   ///< 0 = rigid contact; else soft ground (sinkage) [N/m]
  double contact_damping = 0.0;     ///< with contact_stiffness [N s/m]
};

/// `terrain` as YAML: its name and every contact parameter (the values in effect).
YAML::Node terrainToYaml(const TerrainConfig& terrain);

/// The contact parameters by name (terrains.yaml's keys), in file order.
const std::vector<std::string>& terrainParameterNames();
/// Throws ConfigError "<context>: unknown terrain parameter '<name>': expected one of ..." unless `name` is
/// one of terrainParameterNames().
void requireTerrainParameter(const std::string& name, const std::string& context);
/// The value of parameter `name` (requireTerrainParameter first).
double terrainParameter(const TerrainConfig& terrain, const std::string& name);
/// Sets parameter `name` (requireTerrainParameter first); validateTerrain checks the result.
void setTerrainParameter(TerrainConfig& terrain, const std::string& name, double value);
/// Every parameter's value, in terrainParameterNames() order.
std::vector<double> terrainParameterValues(const TerrainConfig& terrain);
/// The checks of a terrains file's entry, for a terrain a program made: throws ConfigError "<context>: key
/// '<parameter>': value '<v>' is invalid: expected ..." for a value out of its range, or contact damping
/// without contact stiffness (or the reverse).
void validateTerrain(const TerrainConfig& terrain, const std::string& context);

/// All terrains known by name.
class TerrainLibrary
{
public:
  static TerrainLibrary fromYaml(const YAML::Node& root, const std::string& source);
  static TerrainLibrary load(const std::string& path);

  /// Throws ConfigError listing (at most kMaxListedNames of) the known names when `name` is unknown.
  const TerrainConfig& get(const std::string& name) const;
  std::vector<std::string> names() const;

private:
  std::map<std::string, TerrainConfig> terrains_;
  std::vector<std::string> order_;
  std::string source_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_TERRAIN_H
