// Domain randomisation of the training terrain: each episode's contact parameters drawn from uniform ranges
// (the run's `terrain_randomisation` section) around the run's terrain, from the episode's seed.
#ifndef SNAKE_DDQN_RL_TERRAIN_RANDOMISATION_H
#define SNAKE_DDQN_RL_TERRAIN_RANDOMISATION_H

#include <cstdint>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// One randomised contact parameter: uniform in [min, max].
struct TerrainRange
{
  std::string parameter;  ///< a key of terrains.yaml's entries
  double min = 0.0;
  double max = 0.0;
};

/// The run's `terrain_randomisation` section. No ranges (the default): every episode on the run's terrain.
struct TerrainRandomisation
{
  std::vector<TerrainRange> ranges;  ///< in terrainParameterNames() order (whatever the file's): the draws' order

  bool enabled() const { return !ranges.empty(); }
};

/// Reads the section's mapping {ranges: {parameter: [min, max], ...}}; an undefined or null node gives no
/// ranges. Throws ConfigError naming the key and value for an unknown parameter, a range that is not two
/// numbers, min > max, a parameter named twice.
TerrainRandomisation terrainRandomisationFromYaml(const YAML::Node& section, const std::string& source);
YAML::Node terrainRandomisationToYaml(const TerrainRandomisation& randomisation);

/// Throws ConfigError (prefixed with `context`) unless every terrain the ranges can give around `base` is
/// valid: each corner of the box of ranges goes through validateTerrain.
void checkTerrainRandomisation(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                               const std::string& context);

/// The terrain of the episode that resets with `episode_seed`: `base` with each range's parameter drawn
/// uniformly from it, in order, from a generator of its own stream of `episode_seed` (the start and goal
/// draws of the task are not moved). Named "<base> randomised"; `base` itself without ranges.
TerrainConfig drawTerrain(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                          std::uint64_t episode_seed);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TERRAIN_RANDOMISATION_H
