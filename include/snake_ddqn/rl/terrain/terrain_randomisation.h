// Domain randomisation of the training terrain: each episode's contact parameters drawn from uniform ranges
// (the run's `terrain_randomisation` section) around the run's terrain, and optionally a share of the episodes
// on soft ground, from the episode's seed.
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

/// A share of the episodes on soft ground (the ground's contact of the simulator: sinkage, like mud's): a
/// contact parameter that cannot be ranged, since between rigid (0) and mud's stiffness lie grounds too soft to
/// walk on. The other episodes keep the run's terrain's contact.
struct SoftGround
{
  double share = 0.0;              ///< probability of an episode on this ground; 0 = off [1]
  double contact_stiffness = 0.0;  ///< [N/m]
  double contact_damping = 0.0;    ///< [N s/m]

  bool on() const { return share > 0.0; }
};

/// The run's `terrain_randomisation` section. No ranges and no soft ground (the default): every episode on the
/// run's terrain.
struct TerrainRandomisation
{
  std::vector<TerrainRange> ranges;  ///< in terrainParameterNames() order (whatever the file's): the draws' order
  SoftGround soft_ground;

  bool enabled() const { return !ranges.empty() || soft_ground.on(); }
  /// "5 ranges", "5 ranges and soft ground in 50% of the episodes": for messages.
  std::string describe() const;
};

/// Reads the section's mapping {ranges: {parameter: [min, max], ...}, soft_ground: {share, contact_stiffness,
/// contact_damping}}; an undefined or null node gives neither. Throws ConfigError naming the key and value for
/// an unknown parameter, a range that is not two numbers, min > max, a parameter named twice, a share outside
/// [0, 1], a soft ground without positive stiffness and damping, soft ground with the contact also ranged.
TerrainRandomisation terrainRandomisationFromYaml(const YAML::Node& section, const std::string& source);
YAML::Node terrainRandomisationToYaml(const TerrainRandomisation& randomisation);

/// Throws ConfigError (prefixed with `context`) unless every terrain the ranges can give around `base` is
/// valid: each corner of the box of ranges, on the base's contact and on the soft ground, goes through
/// validateTerrain.
void checkTerrainRandomisation(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                               const std::string& context);

/// The terrain of the episode that resets with `episode_seed`: `base` with each range's parameter drawn
/// uniformly from it, in order, then (with a soft ground) the soft ground's contact with probability its share,
/// from a generator of its own stream of `episode_seed` (the start and goal draws of the task are not moved;
/// without soft ground the ranges' draws are the same as with it). Named "<base> randomised"; `base` itself
/// when not enabled().
TerrainConfig drawTerrain(const TerrainRandomisation& randomisation, const TerrainConfig& base,
                          std::uint64_t episode_seed);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TERRAIN_RANDOMISATION_H
