#include "snake_ddqn/rl/navigation/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace snake_ddqn
{
namespace
{
/// This scan's reading of a cell (OccupancyGrid::scan_reading_): a hit outranks a miss.
constexpr unsigned char kNoReading = 0;
constexpr unsigned char kMiss = 1;
constexpr unsigned char kHit = 2;
}  // namespace

PriorMap priorFromRows(const std::vector<std::string>& rows)
{
  if (rows.empty() || rows.front().empty())
    throw std::invalid_argument("priorFromRows: no cells");
  PriorMap prior;
  prior.columns = static_cast<int>(rows.front().size());
  prior.rows = static_cast<int>(rows.size());
  prior.cells.resize(static_cast<std::size_t>(prior.columns) * rows.size());
  for (std::size_t line = 0; line < rows.size(); ++line)
  {
    if (rows[line].size() != rows.front().size())
      throw std::invalid_argument("priorFromRows: row " + std::to_string(line) + " has " +
                                  std::to_string(rows[line].size()) + " cells, the first " +
                                  std::to_string(rows.front().size()));
    // The first line is the top row.
    const std::size_t row = rows.size() - 1 - line;
    for (std::size_t column = 0; column < rows[line].size(); ++column)
    {
      const char c = rows[line][column];
      CellState state = CellState::UNKNOWN;
      if (c == '#')
        state = CellState::OCCUPIED;
      else if (c == '.')
        state = CellState::FREE;
      else if (c != '?')
        throw std::invalid_argument(std::string("priorFromRows: '") + c + "' in row " + std::to_string(line) +
                                    ": expected '#' (occupied), '.' (free) or '?' (unknown)");
      prior.cells[row * static_cast<std::size_t>(prior.columns) + column] = state;
    }
  }
  return prior;
}

OccupancyGrid::OccupancyGrid(const MappingConfig& config, const RangeSensorConfig& sensor, double sensor_offset)
  : config_(config), sensor_(sensor), sensor_offset_(sensor_offset), columns_(0), rows_(0)
{
  config_.validate();
  validateRangeSensor(sensor_, "OccupancyGrid");
  if (!std::isfinite(sensor_offset_))
    throw std::invalid_argument("OccupancyGrid: the sensor offset is not finite");
  columns_ = config_.columns();
  rows_ = config_.rows();
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  log_odds_.assign(cells, 0.0);
  scan_reading_.assign(cells, kNoReading);
}

void OccupancyGrid::reset()
{
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0);
  ++occupied_revision_;
}

void OccupancyGrid::reset(const PriorMap& prior)
{
  if (prior.columns != columns_ || prior.rows != rows_ || prior.cells.size() != log_odds_.size())
    throw std::invalid_argument("OccupancyGrid::reset: the prior has " + std::to_string(prior.columns) + " x " +
                                std::to_string(prior.rows) + " cells, the grid " + std::to_string(columns_) +
                                " x " + std::to_string(rows_));
  for (std::size_t i = 0; i < log_odds_.size(); ++i)
    log_odds_[i] = prior.cells[i] == CellState::OCCUPIED ? config_.max_log_odds
                   : prior.cells[i] == CellState::FREE   ? config_.min_log_odds
                                                         : 0.0;
  ++occupied_revision_;
}

void OccupancyGrid::update(const HeadPose& head, const std::vector<double>& ranges)
{
  if (ranges.size() != static_cast<std::size_t>(sensor_.rays))
    throw std::invalid_argument("OccupancyGrid::update: " + std::to_string(ranges.size()) + " ranges, the sensor has " +
                                std::to_string(sensor_.rays) + " rays");
  if (!std::isfinite(head.x) || !std::isfinite(head.y) || !std::isfinite(head.yaw))
    throw std::invalid_argument("OccupancyGrid::update: the head pose is not finite");
  const double x0 = head.x + sensor_offset_ * std::cos(head.yaw);
  const double y0 = head.y + sensor_offset_ * std::sin(head.yaw);
  // No ray of a sensor farther than range_max from the grid reaches it (and its cell numbers need not fit an
  // int).
  const double reach_max = sensor_.range_max;
  if (x0 < config_.origin_x - reach_max || x0 > config_.origin_x + columns_ * config_.resolution + reach_max ||
      y0 < config_.origin_y - reach_max || y0 > config_.origin_y + rows_ * config_.resolution + reach_max)
    return;
  // The ray angles exactly as SnakeWorld::rangeScan casts them.
  const double fov = sensor_.field_of_view * M_PI / 180.0;
  const double increment = fov / (sensor_.rays - 1);
  for (int i = 0; i < sensor_.rays; ++i)
  {
    const double range = ranges[static_cast<std::size_t>(i)];
    if (!(range >= 0.0))
      continue;  // NaN (or negative): no reading
    const bool hit = range < sensor_.range_max;
    const double reach = hit ? range : sensor_.range_max;
    const double angle = head.yaw - fov / 2 + i * increment;
    traceRay(x0, y0, x0 + reach * std::cos(angle), y0 + reach * std::sin(angle), hit);
  }
  bool occupied_changed = false;
  for (const std::size_t cell : touched_)
  {
    const double step = scan_reading_[cell] == kHit ? config_.hit_log_odds : config_.miss_log_odds;
    const bool was_occupied = log_odds_[cell] >= config_.occupied_log_odds;
    log_odds_[cell] = std::clamp(log_odds_[cell] + step, config_.min_log_odds, config_.max_log_odds);
    occupied_changed = occupied_changed || was_occupied != (log_odds_[cell] >= config_.occupied_log_odds);
    scan_reading_[cell] = kNoReading;
  }
  if (occupied_changed)
    ++occupied_revision_;
  touched_.clear();
}

void OccupancyGrid::traceRay(double x0, double y0, double x1, double y1, bool hit)
{
  auto mark = [&](int column, int row, unsigned char reading) {
    const GridCell cell{ column, row };
    if (!contains(cell))
      return;
    const std::size_t i = index(cell);
    if (scan_reading_[i] == kNoReading)
      touched_.push_back(i);
    scan_reading_[i] = std::max(scan_reading_[i], reading);
  };
  // Amanatides and Woo's traversal in cell units: every cell the segment passes through, in order.
  const double gx0 = (x0 - config_.origin_x) / config_.resolution, gy0 = (y0 - config_.origin_y) / config_.resolution;
  const double gx1 = (x1 - config_.origin_x) / config_.resolution, gy1 = (y1 - config_.origin_y) / config_.resolution;
  int column = static_cast<int>(std::floor(gx0)), row = static_cast<int>(std::floor(gy0));
  const int end_column = static_cast<int>(std::floor(gx1)), end_row = static_cast<int>(std::floor(gy1));
  const double dx = gx1 - gx0, dy = gy1 - gy0;
  const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kNever;
  const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kNever;
  // Fraction of the segment at which it crosses the next column / row boundary.
  double next_x = dx != 0.0 ? (step_x > 0 ? column + 1 - gx0 : gx0 - column) * delta_x : kNever;
  double next_y = dy != 0.0 ? (step_y > 0 ? row + 1 - gy0 : gy0 - row) * delta_y : kNever;
  // Each step moves one column or one row: the end cell is |columns| + |rows| steps away.
  int steps = std::abs(end_column - column) + std::abs(end_row - row);
  while (steps-- > 0)
  {
    mark(column, row, kMiss);
    if (next_x < next_y)
    {
      column += step_x;
      next_x += delta_x;
    }
    else
    {
      row += step_y;
      next_y += delta_y;
    }
  }
  mark(end_column, end_row, hit ? kHit : kMiss);
}

PlanePoint OccupancyGrid::cellCentre(const GridCell& cell) const
{
  return { config_.origin_x + (cell.column + 0.5) * config_.resolution,
           config_.origin_y + (cell.row + 0.5) * config_.resolution };
}

CellState OccupancyGrid::state(const GridCell& cell) const
{
  if (!contains(cell))
    return CellState::UNKNOWN;
  const double l = log_odds_[index(cell)];
  if (l >= config_.occupied_log_odds)
    return CellState::OCCUPIED;
  return l <= config_.free_log_odds ? CellState::FREE : CellState::UNKNOWN;
}

double OccupancyGrid::logOdds(const GridCell& cell) const
{
  return contains(cell) ? log_odds_[index(cell)] : 0.0;
}

}  // namespace snake_ddqn
