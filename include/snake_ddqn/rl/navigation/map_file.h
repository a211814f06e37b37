// A prior map from a file in map_server's format (the ROS 1 map files a lab has): a YAML description and a
// PGM image, resampled onto the occupancy grid's cells.
#ifndef SNAKE_DDQN_RL_MAP_FILE_H
#define SNAKE_DDQN_RL_MAP_FILE_H

#include <string>

#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"

namespace snake_ddqn
{
/// Largest map image loadMapFile reads [bytes] (a 4000 x 4000 map at 8 bits is 16 MB).
constexpr std::size_t kMaxMapImageBytes = 64u << 20;

/// Reads map_server's YAML at `path` ({image, resolution, origin: [x, y, yaw], occupied_thresh, free_thresh,
/// negate, mode: trinary}; image relative to the YAML's folder) and its 8-bit PGM (P5) image, and gives
/// each cell of a grid of `grid` the state of the image pixel under the cell's centre: occupied where the
/// pixel's occupancy (255 - value) / 255 (value / 255 with negate 1) is above occupied_thresh, free below
/// free_thresh, unknown between them and outside the image. Throws ConfigError naming the file, the key,
/// the value and what was expected for a bad key or value (an origin turned by a yaw other than 0 too), an
/// image that is missing, not an 8-bit P5 PGM, truncated or larger than kMaxMapImageBytes.
PriorMap loadMapFile(const std::string& path, const MappingConfig& grid);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_MAP_FILE_H
