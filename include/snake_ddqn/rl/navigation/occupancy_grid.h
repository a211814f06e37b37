// A map of what the head's range sensor has seen: log-odds occupancy per cell, free along each ray and
// occupied at its end, over the world frame's plane.
//
// Worked example (the defaults, a grid cell 5 cm): a ray that ends 1.0 m ahead adds miss_log_odds (-0.4)
// once to each cell it crossed before its end (free at once: -0.4 <= free_log_odds -0.3) and hit_log_odds
// (0.85) to the cell of its end (occupied at once: >= 0.5). When that obstacle has moved away, the same ray
// runs on to range_max through that cell: 0.45, 0.05 (unknown), -0.35 (free) after three more scans.
#ifndef SNAKE_DDQN_RL_OCCUPANCY_GRID_H
#define SNAKE_DDQN_RL_OCCUPANCY_GRID_H

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// What the map says of a cell.
enum class CellState : int
{
  UNKNOWN = 0,   ///< never seen, or the readings disagree (log-odds between the two thresholds)
  FREE = 1,      ///< log-odds <= MappingConfig::free_log_odds
  OCCUPIED = 2,  ///< log-odds >= MappingConfig::occupied_log_odds
};

/// A cell's column (along x) and row (along y), from the grid's lower-left corner.
struct GridCell
{
  int column = 0;
  int row = 0;

  bool operator==(const GridCell& other) const { return column == other.column && row == other.row; }
  bool operator<(const GridCell& other) const
  {
    return row != other.row ? row < other.row : column < other.column;
  }
};

/// A map known beforehand: one CellState per cell, row-major from the lower-left corner (cells[row *
/// columns + column]), the grid's size.
struct PriorMap
{
  int columns = 0;
  int rows = 0;
  std::vector<CellState> cells;
};

/// A prior from a picture in text, the top row first (as it reads on the page): '#' occupied, '.' free,
/// '?' unknown. Throws std::invalid_argument for rows of different lengths, no rows, or another character.
PriorMap priorFromRows(const std::vector<std::string>& rows);

/// The log-odds grid. Cells outside it are unknown; readings beyond it are dropped.
class OccupancyGrid
{
public:
  /// `sensor` is the range sensor whose scans update() gets; its rays start `sensor_offset` [m] ahead of
  /// the head's centre along its heading (SnakeWorld: half a link length, the nose). Throws ConfigError for
  /// a config that MappingConfig::validate or a sensor that validateRangeSensor refuses.
  OccupancyGrid(const MappingConfig& config, const RangeSensorConfig& sensor, double sensor_offset);

  /// Every cell unknown (log-odds 0): an episode's start without a map.
  void reset();
  /// Every cell as `prior` says: occupied at max_log_odds, free at min_log_odds, unknown at 0 (readings can
  /// still overturn it). Throws std::invalid_argument when its size is not the grid's.
  void reset(const PriorMap& prior);

  /// One scan from the head at `head`: `ranges` as SnakeWorld::rangeScan gives them, ray i at yaw -
  /// field_of_view / 2 + i * field_of_view / (rays - 1), +infinity (or anything not below range_max) for
  /// no hit, NaN for no reading. A ray with a hit adds miss_log_odds to every cell it crossed before the
  /// cell of its end and hit_log_odds to that one; a ray without marks every cell up to range_max free.
  /// Each cell changes at most once per scan, a hit before a miss (the cells near the head that many rays
  /// cross count as one reading). Throws std::invalid_argument when ranges.size() is not sensor.rays.
  void update(const HeadPose& head, const std::vector<double>& ranges);

  /// The cell holding world point (x, y) [m], or none outside the grid.
  std::optional<GridCell> cellAt(double x, double y) const
  {
    const double column = std::floor((x - config_.origin_x) / config_.resolution);
    const double row = std::floor((y - config_.origin_y) / config_.resolution);
    if (!(column >= 0.0 && column < columns_ && row >= 0.0 && row < rows_))
      return std::nullopt;
    return GridCell{ static_cast<int>(column), static_cast<int>(row) };
  }
  /// The centre of `cell` in the world frame [m].
  PlanePoint cellCentre(const GridCell& cell) const;
  bool contains(const GridCell& cell) const
  {
    return cell.column >= 0 && cell.column < columns_ && cell.row >= 0 && cell.row < rows_;
  }
  /// UNKNOWN outside the grid.
  CellState state(const GridCell& cell) const;
  bool occupied(const GridCell& cell) const { return state(cell) == CellState::OCCUPIED; }
  bool free(const GridCell& cell) const { return state(cell) == CellState::FREE; }
  bool unknown(const GridCell& cell) const { return state(cell) == CellState::UNKNOWN; }
  /// 0 outside the grid.
  double logOdds(const GridCell& cell) const;

  /// Changes whenever the set of occupied cells may have changed (a reset, or a scan that turned a cell
  /// occupied or no longer occupied), and only then: a plan over the grown obstacles of an unchanged revision
  /// is still the plan of this grid (free and unknown cells are both passable).
  std::uint64_t occupiedRevision() const { return occupied_revision_; }

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  const MappingConfig& config() const { return config_; }
  const RangeSensorConfig& sensor() const { return sensor_; }

private:
  std::size_t index(const GridCell& cell) const
  {
    return static_cast<std::size_t>(cell.row) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(cell.column);
  }
  /// Marks the cells from (x0, y0) to (x1, y1) [m] in this scan: the crossed ones as misses, the last one as
  /// a hit when `hit`.
  void traceRay(double x0, double y0, double x1, double y1, bool hit);

  MappingConfig config_;
  RangeSensorConfig sensor_;
  double sensor_offset_;
  int columns_;
  int rows_;
  std::vector<double> log_odds_;
  std::uint64_t occupied_revision_ = 0;
  /// This scan's reading of each cell: 0 none, 1 miss, 2 hit; touched_ lists the cells to apply and clear.
  std::vector<unsigned char> scan_reading_;
  std::vector<std::size_t> touched_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_OCCUPANCY_GRID_H
