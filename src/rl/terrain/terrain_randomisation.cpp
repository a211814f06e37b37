#include "snake_ddqn/rl/terrain/terrain_randomisation.h"

#include <algorithm>
#include <random>

#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
namespace
{
/// The generator stream of an episode seed that draws the terrain (the task's own draws use the seed itself).
constexpr std::uint64_t kTerrainStream = 1;
/// At most this many ranges (every terrain parameter once; the corners to check are 2^ranges).
constexpr std::size_t kMaxRanges = 16;

void setSoftContact(TerrainConfig& terrain, const SoftGround& soft)
{
  terrain.contact_stiffness = soft.contact_stiffness;
  terrain.contact_damping = soft.contact_damping;
}

SoftGround softGroundFromYaml(ConfigReader reader, const std::vector<TerrainRange>& ranges)
{
  SoftGround soft;
  soft.share = reader.getDouble("share", 0.0, 0.0, 1.0);
  soft.contact_stiffness = reader.getDouble("contact_stiffness", 0.0, 0.0, 1e9);
  soft.contact_damping = reader.getDouble("contact_damping", 0.0, 0.0, 1e7);
  reader.finish();
  if (!soft.on())
    return soft;
  if (!(soft.contact_stiffness > 0.0))
    reader.fail("contact_stiffness", doubleToYamlText(soft.contact_stiffness), "a positive value (0 is rigid)");
  if (!(soft.contact_damping > 0.0))
    reader.fail("contact_damping", doubleToYamlText(soft.contact_damping), "a positive value (0 is rigid)");
  for (const TerrainRange& range : ranges)
    if (range.parameter == "contact_stiffness" || range.parameter == "contact_damping")
      throw ConfigError(reader.context() + ": soft ground and a range of '" + range.parameter +
                        "' both given: expected one of them");
  return soft;
}
}  // namespace

std::string TerrainRandomisation::describe() const
{
  std::string text = std::to_string(ranges.size()) + (ranges.size() == 1 ? " range" : " ranges");
  if (soft_ground.on())
    text += " and soft ground in " + doubleToYamlText(100.0 * soft_ground.share) + "% of the episodes";
  return text;
}

TerrainRandomisation terrainRandomisationFromYaml(const YAML::Node& section, const std::string& source)
{
  TerrainRandomisation randomisation;
  if (!section.IsDefined() || section.IsNull())
    return randomisation;
  ConfigReader top(section, source);
  ConfigReader ranges = top.child("ranges");
  for (const std::string& parameter : ranges.keys())
  {
    requireTerrainParameter(parameter, ranges.context());
    for (const TerrainRange& seen : randomisation.ranges)
      if (seen.parameter == parameter)
        ranges.fail(parameter, "a second range", "each parameter once");
    const std::vector<double> bounds = ranges.getDoubleList(parameter, {}, -1e12, 1e12, 2);
    if (bounds.size() != 2)
      ranges.fail(parameter, "[]", "[min, max]");
    if (!(bounds[0] <= bounds[1]))
      ranges.fail(parameter, "[" + doubleToYamlText(bounds[0]) + ", " + doubleToYamlText(bounds[1]) + "]",
                  "[min, max] with min <= max");
    randomisation.ranges.push_back({ parameter, bounds[0], bounds[1] });
  }
  // Drawn in the terrain parameters' order, not the file's: a mapping's order does not survive the ROS parameter
  // server (it sorts keys), and the same ranges must give the same terrains in every program.
  const std::vector<std::string>& order = terrainParameterNames();
  const auto rank = [&order](const TerrainRange& r) { return std::find(order.begin(), order.end(), r.parameter); };
  std::sort(randomisation.ranges.begin(), randomisation.ranges.end(),
            [&rank](const TerrainRange& a, const TerrainRange& b) { return rank(a) < rank(b); });
  if (randomisation.ranges.size() > kMaxRanges)
    throw ConfigError(ranges.context() + ": " + std::to_string(randomisation.ranges.size()) +
                      " ranges: expected at most " + std::to_string(kMaxRanges));
  randomisation.soft_ground = softGroundFromYaml(top.child("soft_ground"), randomisation.ranges);
  top.finish();
  return randomisation;
}

YAML::Node terrainRandomisationToYaml(const TerrainRandomisation& randomisation)
{
  YAML::Node ranges(YAML::NodeType::Map);
  for (const TerrainRange& range : randomisation.ranges)
  {
    YAML::Node bounds(YAML::NodeType::Sequence);
    bounds.push_back(doubleToYamlText(range.min));
    bounds.push_back(doubleToYamlText(range.max));
    bounds.SetStyle(YAML::EmitterStyle::Flow);
    ranges[range.parameter] = bounds;
  }
  YAML::Node node(YAML::NodeType::Map);
  node["ranges"] = ranges;
  if (randomisation.soft_ground.on())  // off: as before soft ground existed (stored configs read back)
  {
    YAML::Node soft(YAML::NodeType::Map);
    soft["share"] = doubleToYamlText(randomisation.soft_ground.share);
    soft["contact_stiffness"] = doubleToYamlText(randomisation.soft_ground.contact_stiffness);
    soft["contact_damping"] = doubleToYamlText(randomisation.soft_ground.contact_damping);
    node["soft_ground"] = soft;
  }
  return node;
}

void checkTerrainRandomisation(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                               const std::string& context)
{
  const std::size_t n = randomisation.ranges.size();
  const bool soft = randomisation.soft_ground.on();
  for (std::size_t corner = 0; corner < (std::size_t{ 1 } << (soft ? n + 1 : n)); ++corner)
  {
    TerrainConfig terrain = base;
    std::string description;
    if (corner >> n)
    {
      setSoftContact(terrain, randomisation.soft_ground);
      description = "the soft ground's contact" + std::string(n ? ", " : "");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const TerrainRange& range = randomisation.ranges[i];
      const double value = (corner >> i) & 1 ? range.max : range.min;
      setTerrainParameter(terrain, range.parameter, value);
      description += (i ? ", " : "") + range.parameter + " " + doubleToYamlText(value);
    }
    validateTerrain(terrain, context + ": the terrain with " + description + " (the rest from terrain '" +
                                 base.name + "')");
  }
}

TerrainConfig drawTerrain(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                          std::uint64_t episode_seed)
{
  if (!randomisation.enabled())
    return base;
  std::mt19937_64 rng(streamSeed(episode_seed, kTerrainStream));
  TerrainConfig terrain = base;
  terrain.name = base.name + " randomised";
  for (const TerrainRange& range : randomisation.ranges)
    setTerrainParameter(terrain, range.parameter, uniformReal(rng, range.min, range.max));
  if (randomisation.soft_ground.on() && uniform01(rng) < randomisation.soft_ground.share)
    setSoftContact(terrain, randomisation.soft_ground);
  return terrain;
}

}  // namespace snake_ddqn
