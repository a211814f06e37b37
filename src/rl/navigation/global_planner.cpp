#include "snake_ddqn/rl/navigation/global_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "snake_ddqn/common/angles.h"

namespace snake_ddqn
{
namespace
{
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// An arc costs this much more than a straight of the same length: of two plans of about the same length,
/// the one that turns less.
constexpr double kTurnCost = 1.1;

/// What a cell is to the search.
enum class Passage : unsigned char
{
  OPEN = 0,
  GROWN = 1,     ///< within the grown band of an obstacle: passable only on the way out of it from the start
  OCCUPIED = 2,  ///< never (but the head's own cell)
};

/// One state of the search: a pose, its cost from the start and how it was reached.
struct Node
{
  PathPose pose;
  double cost = 0.0;     ///< path length from the head, arcs weighted by kTurnCost [m]
  int parent = -1;       ///< index into the node list; -1 for the start
  int primitive = -1;    ///< the primitive from the parent (Primitives)
  bool leaving = false;  ///< still inside the grown band the head started in
};

/// An entry of the open list: lower estimate first, then the one pushed first.
struct Entry
{
  double estimate;
  std::uint64_t order;
  int node;
  bool operator<(const Entry& other) const
  {
    // std::priority_queue pops the largest: the largest is the lowest estimate, then the earliest.
    return estimate != other.estimate ? estimate > other.estimate : order > other.order;
  }
};

/// The motion primitives cut into pieces: per primitive (0 left, 1 straight, 2 right: curvature
/// +1 / turn_radius, 0, -1 / turn_radius, left counter-clockwise) the pose after each piece in the frame of
/// the pose it starts from. Computed once per plan, so that an expansion costs one sine and cosine, not one
/// per piece.
class Primitives
{
public:
  Primitives(double turn_radius, double step_length, int pieces)
  {
    for (int primitive = 0; primitive < kCount; ++primitive)
    {
      const double kappa = primitive == 0 ? 1.0 / turn_radius : primitive == 2 ? -1.0 / turn_radius : 0.0;
      for (int k = 1; k <= pieces; ++k)
      {
        const double s = step_length * k / pieces;
        // The arc of curvature kappa from the origin heading along x, or the straight.
        pieces_[primitive].push_back(kappa == 0.0 ? PathPose{ s, 0.0, 0.0 }
                                                  : PathPose{ std::sin(kappa * s) / kappa,
                                                              (1.0 - std::cos(kappa * s)) / kappa, kappa * s });
      }
    }
  }

  /// The pose after piece `k` (0-based) of `primitive` from `from`, whose heading's cosine and sine are `c`
  /// and `s`.
  PathPose after(const PathPose& from, double c, double s, int primitive, int k) const
  {
    const PlanePoint p = pointAfter(from, c, s, primitive, k);
    // The heading into [-pi, pi]; +pi and -pi are the same heading.
    return { p.x, p.y, wrapRadians(from.yaw + pieces_[primitive][static_cast<std::size_t>(k)].yaw) };
  }
  /// Its position only (what the collision check needs).
  PlanePoint pointAfter(const PathPose& from, double c, double s, int primitive, int k) const
  {
    const PathPose& d = pieces_[primitive][static_cast<std::size_t>(k)];
    return { from.x + c * d.x - s * d.y, from.y + s * d.x + c * d.y };
  }
  int pieces() const { return static_cast<int>(pieces_[0].size()); }
  static bool turns(int primitive) { return primitive != 1; }

  static constexpr int kCount = 3;

private:
  std::vector<PathPose> pieces_[kCount];
};

/// The map's cells as the search sees them and the grid distance from each to the goal.
class SearchGrid
{
public:
  SearchGrid(const OccupancyGrid& grid, double inflation) : grid_(grid), passage_(cellCount(), Passage::OPEN)
  {
    const double resolution = grid.config().resolution;
    const double reach = inflation + 0.5 * resolution;
    const int span = static_cast<int>(std::floor(reach / resolution));
    std::vector<GridCell> disk;
    for (int dy = -span; dy <= span; ++dy)
      for (int dx = -span; dx <= span; ++dx)
        if (std::hypot(dx, dy) * resolution <= reach)
          disk.push_back({ dx, dy });
    for (int row = 0; row < grid.rows(); ++row)
      for (int column = 0; column < grid.columns(); ++column)
      {
        if (!grid.occupied({ column, row }))
          continue;
        passage_[index({ column, row })] = Passage::OCCUPIED;
        for (const GridCell& d : disk)
        {
          const GridCell near{ column + d.column, row + d.row };
          if (grid.contains(near) && passage_[index(near)] == Passage::OPEN)
            passage_[index(near)] = Passage::GROWN;
        }
      }
  }

  std::size_t cellCount() const
  {
    return static_cast<std::size_t>(grid_.columns()) * static_cast<std::size_t>(grid_.rows());
  }
  std::size_t index(const GridCell& c) const
  {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(grid_.columns()) +
           static_cast<std::size_t>(c.column);
  }
  Passage passage(const GridCell& c) const { return passage_[index(c)]; }

  /// Dijkstra over the open cells, 8-connected, from every open cell whose centre lies within `tolerance` of
  /// `goal` (each at 0): the grid distance to the goal region, +infinity where it cannot be reached. False
  /// when no cell of the goal region is open. Distances count kSideUnits per cell side and kDiagonalUnits per
  /// diagonal, so that a bucket queue (Dial's algorithm) does it in time linear in the cells.
  bool computeGoalDistance(const PlanePoint& goal, double tolerance)
  {
    distance_.assign(cellCount(), kUnreached);
    std::vector<std::vector<std::uint32_t>> buckets(kDiagonalUnits + 1);
    std::size_t pending = 0;
    const int span = static_cast<int>(std::ceil(tolerance / grid_.config().resolution)) + 1;
    const std::optional<GridCell> centre = grid_.cellAt(goal.x, goal.y);
    if (centre)
      for (int dy = -span; dy <= span; ++dy)
        for (int dx = -span; dx <= span; ++dx)
        {
          const GridCell c{ centre->column + dx, centre->row + dy };
          if (!grid_.contains(c) || passage(c) != Passage::OPEN)
            continue;
          const PlanePoint p = grid_.cellCentre(c);
          if (std::hypot(p.x - goal.x, p.y - goal.y) <= tolerance)
          {
            distance_[index(c)] = 0;
            buckets[0].push_back(static_cast<std::uint32_t>(index(c)));
            ++pending;
          }
        }
    if (pending == 0)
      return false;
    const std::size_t columns = static_cast<std::size_t>(grid_.columns());
    // Each step adds kSideUnits or kDiagonalUnits < buckets.size(): a new entry never lands in the bucket
    // being emptied.
    for (std::uint32_t d = 0; pending > 0; ++d)
    {
      std::vector<std::uint32_t>& bucket = buckets[d % buckets.size()];
      while (!bucket.empty())
      {
        const std::size_t i = bucket.back();
        bucket.pop_back();
        --pending;
        if (distance_[i] != d)
          continue;  // reached more cheaply since
        const GridCell c{ static_cast<int>(i % columns), static_cast<int>(i / columns) };
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const GridCell n{ c.column + dx, c.row + dy };
            if ((dx == 0 && dy == 0) || !grid_.contains(n) || passage(n) != Passage::OPEN)
              continue;
            const std::uint32_t next = d + (dx != 0 && dy != 0 ? kDiagonalUnits : kSideUnits);
            if (next < distance_[index(n)])
            {
              distance_[index(n)] = next;
              buckets[next % buckets.size()].push_back(static_cast<std::uint32_t>(index(n)));
              ++pending;
            }
          }
      }
    }
    return true;
  }

  /// From the open cell `start` (`from` in it) down the grid distance to the goal region, 8-connected: each
  /// step to the neighbour of least distance (the first of equal ones, rows then columns from below left),
  /// poses at the cells' centres heading along the step; empty when `start` is cut off from the goal.
  std::vector<PathPose> descent(const GridCell& start, const PlanePoint& from) const
  {
    std::vector<PathPose> path;
    if (distance_[index(start)] == kUnreached)
      return path;
    path.push_back({ from.x, from.y, 0.0 });
    GridCell at = start;
    while (distance_[index(at)] > 0)
    {
      GridCell next = at;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const GridCell n{ at.column + dx, at.row + dy };
          if (grid_.contains(n) && distance_[index(n)] < distance_[index(next)])
            next = n;
        }
      at = next;  // the distance falls at every step: the walk ends at the goal region
      const PlanePoint centre = grid_.cellCentre(at);
      const PathPose& last = path.back();
      path.push_back({ centre.x, centre.y, std::atan2(centre.y - last.y, centre.x - last.x) });
    }
    if (path.size() > 1)
      path.front().yaw = path[1].yaw;
    return path;
  }

  /// The grid distance from the cell of `p` to the goal [m]; +infinity outside the grid.
  double goalDistance(const PathPose& p) const
  {
    const std::optional<GridCell> c = grid_.cellAt(p.x, p.y);
    if (!c || distance_[index(*c)] == kUnreached)
      return kInfinity;
    return distance_[index(*c)] * grid_.config().resolution / kSideUnits;
  }

  const std::vector<Passage>& passages() const { return passage_; }

private:
  /// Grid distance units: 10 per side, 14 per diagonal (1.4 for sqrt 2: never more than the straight line).
  static constexpr std::uint32_t kSideUnits = 10;
  static constexpr std::uint32_t kDiagonalUnits = 14;
  static constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

  const OccupancyGrid& grid_;
  std::vector<Passage> passage_;
  std::vector<std::uint32_t> distance_;
};

}  // namespace

const char* planStatusName(PlanStatus status)
{
  switch (status)
  {
    case PlanStatus::FOUND:
      return "found";
    case PlanStatus::EXPANSION_LIMIT:
      return "expansion_limit";
    case PlanStatus::NO_PATH:
      break;
  }
  return "no_path";
}

GlobalPlanner::GlobalPlanner(const PlannerConfig& config) : config_(config)
{
  config_.validate();
}

std::vector<bool> GlobalPlanner::blockedCells(const OccupancyGrid& grid) const
{
  const SearchGrid search(grid, config_.inflation());
  std::vector<bool> blocked;
  blocked.reserve(search.passages().size());
  for (const Passage p : search.passages())
    blocked.push_back(p != Passage::OPEN);
  return blocked;
}

Plan GlobalPlanner::plan(const OccupancyGrid& grid, const HeadPose& head, const PlanePoint& goal) const
{
  Plan result;
  if (!std::isfinite(head.x) || !std::isfinite(head.y) || !std::isfinite(head.yaw) || !std::isfinite(goal.x) ||
      !std::isfinite(goal.y))
    throw std::invalid_argument("GlobalPlanner::plan: the head pose or the goal is not finite");
  const std::optional<GridCell> head_cell = grid.cellAt(head.x, head.y);
  if (!head_cell)
    return result;  // NO_PATH: the head is off the map
  SearchGrid search(grid, config_.inflation());
  if (!search.computeGoalDistance(goal, config_.goal_tolerance))
    return result;  // NO_PATH: every cell near the goal blocked
  const bool start_leaving = search.passage(*head_cell) != Passage::OPEN;
  if (!start_leaving && search.goalDistance({ head.x, head.y, 0.0 }) == kInfinity)
    return result;  // NO_PATH: the head's cell and the goal are cut off from each other

  // The search bins: position_bin squares over the grid, heading_bins sectors centred on 0, 2 pi / bins, ...
  const MappingConfig& map = grid.config();
  const int bins_x = static_cast<int>(std::ceil(grid.columns() * map.resolution / config_.position_bin));
  const int bins_y = static_cast<int>(std::ceil(grid.rows() * map.resolution / config_.position_bin));
  const double sector = 2.0 * M_PI / config_.heading_bins;
  auto binOf = [&](const PathPose& p) {
    const int bx = std::clamp(static_cast<int>(std::floor((p.x - map.origin_x) / config_.position_bin)), 0, bins_x - 1);
    const int by = std::clamp(static_cast<int>(std::floor((p.y - map.origin_y) / config_.position_bin)), 0, bins_y - 1);
    int bh = static_cast<int>(std::floor(p.yaw / sector + 0.5)) % config_.heading_bins;
    if (bh < 0)
      bh += config_.heading_bins;
    return (static_cast<std::size_t>(by) * static_cast<std::size_t>(bins_x) + static_cast<std::size_t>(bx)) *
               static_cast<std::size_t>(config_.heading_bins) +
           static_cast<std::size_t>(bh);
  };
  const std::size_t bin_count = static_cast<std::size_t>(bins_x) * static_cast<std::size_t>(bins_y) *
                                static_cast<std::size_t>(config_.heading_bins);
  std::vector<double> best_cost(bin_count, kInfinity);
  std::vector<bool> closed(bin_count, false);

  // Each primitive is checked (and output) at points at most a grid cell apart.
  const Primitives primitives(config_.turn_radius, config_.step_length,
                              std::max(1, static_cast<int>(std::ceil(config_.step_length / map.resolution))));
  auto euclidean = [&](const PathPose& p) { return std::hypot(p.x - goal.x, p.y - goal.y); };
  // The estimate to go: the grid distance to the goal; inside the start's grown band, where the grid
  // distance is not defined, the straight-line distance.
  auto toGo = [&](const PathPose& p, bool leaving) { return leaving ? euclidean(p) : search.goalDistance(p); };

  std::vector<Node> nodes;
  std::priority_queue<Entry> open;
  std::uint64_t order = 0;
  Node start;
  start.pose = { head.x, head.y, wrapRadians(head.yaw) };
  start.leaving = start_leaving;
  nodes.push_back(start);
  best_cost[binOf(start.pose)] = 0.0;
  open.push({ toGo(start.pose, start.leaving), order++, 0 });
  int reached = -1;
  while (!open.empty())
  {
    const Entry entry = open.top();
    open.pop();
    const Node current = nodes[static_cast<std::size_t>(entry.node)];
    const std::size_t bin = binOf(current.pose);
    if (closed[bin])
      continue;
    closed[bin] = true;
    if (euclidean(current.pose) <= config_.goal_tolerance)
    {
      reached = entry.node;
      break;
    }
    if (result.expansions >= config_.max_expansions)
    {
      result.status = PlanStatus::EXPANSION_LIMIT;
      if (!start_leaving)
        result.grid_path = search.descent(*head_cell, { head.x, head.y });
      return result;
    }
    ++result.expansions;
    const double c = std::cos(current.pose.yaw), s = std::sin(current.pose.yaw);
    for (int primitive = 0; primitive < Primitives::kCount; ++primitive)
    {
      bool leaving = current.leaving;
      bool passable = true;
      for (int k = 0; k < primitives.pieces() && passable; ++k)
      {
        const PlanePoint point = primitives.pointAfter(current.pose, c, s, primitive, k);
        const std::optional<GridCell> cell = grid.cellAt(point.x, point.y);
        if (!cell)
        {
          passable = false;
          break;
        }
        const Passage passage = search.passage(*cell);
        if (passage == Passage::OPEN)
          leaving = false;
        else if (!leaving || (passage == Passage::OCCUPIED && !(*cell == *head_cell)))
          passable = false;  // on the way out: the grown band and the head's own cell, nothing else
      }
      if (!passable)
        continue;
      const PathPose end = primitives.after(current.pose, c, s, primitive, primitives.pieces() - 1);
      const double to_go = toGo(end, leaving);
      if (to_go == kInfinity)
        continue;  // cut off from the goal
      Node next;
      next.pose = end;
      next.cost = current.cost + config_.step_length * (Primitives::turns(primitive) ? kTurnCost : 1.0);
      next.parent = entry.node;
      next.primitive = primitive;
      next.leaving = leaving;
      const std::size_t next_bin = binOf(end);
      if (closed[next_bin] || !(next.cost < best_cost[next_bin]))
        continue;
      best_cost[next_bin] = next.cost;
      nodes.push_back(next);
      open.push({ next.cost + to_go, order++, static_cast<int>(nodes.size() - 1) });
    }
  }
  if (reached < 0)
  {
    // NO_PATH: every reachable state expanded; the grid still leads to the goal (the turning circle does not).
    if (!start_leaving)
      result.grid_path = search.descent(*head_cell, { head.x, head.y });
    return result;
  }

  // The poses from the head: each primitive regenerated piece by piece from its parent's pose, exactly the
  // points that were checked.
  std::vector<int> chain;
  for (int n = reached; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  result.poses.push_back(nodes[static_cast<std::size_t>(chain.front())].pose);
  for (std::size_t i = 1; i < chain.size(); ++i)
  {
    const Node& node = nodes[static_cast<std::size_t>(chain[i])];
    const PathPose& from = nodes[static_cast<std::size_t>(node.parent)].pose;
    const double c = std::cos(from.yaw), s = std::sin(from.yaw);
    for (int k = 0; k < primitives.pieces(); ++k)
      result.poses.push_back(primitives.after(from, c, s, node.primitive, k));
  }
  result.status = PlanStatus::FOUND;
  return result;
}

PlanePoint lookaheadPoint(const std::vector<PathPose>& path, const PlanePoint& head, double distance)
{
  if (path.empty())
    throw std::invalid_argument("lookaheadPoint: the path is empty");
  if (!(distance >= 0.0))
    throw std::invalid_argument("lookaheadPoint: the distance is negative");
  if (path.size() == 1)
    return { path.front().x, path.front().y };
  // The nearest point: on segment `nearest`, at `fraction` of its length.
  std::size_t nearest = 0;
  double fraction = 0.0;
  double nearest_distance = kInfinity;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double length2 = dx * dx + dy * dy;
    const double t =
        length2 > 0.0 ? std::clamp(((head.x - path[i].x) * dx + (head.y - path[i].y) * dy) / length2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(head.x - (path[i].x + t * dx), head.y - (path[i].y + t * dy));
    if (d < nearest_distance)
    {
      nearest_distance = d;
      nearest = i;
      fraction = t;
    }
  }
  // Walk on from there.
  double left = distance;
  PlanePoint from{ path[nearest].x + fraction * (path[nearest + 1].x - path[nearest].x),
                   path[nearest].y + fraction * (path[nearest + 1].y - path[nearest].y) };
  for (std::size_t i = nearest + 1; i < path.size(); ++i)
  {
    const double length = std::hypot(path[i].x - from.x, path[i].y - from.y);
    if (length >= left && length > 0.0)
    {
      const double t = left / length;
      return { from.x + t * (path[i].x - from.x), from.y + t * (path[i].y - from.y) };
    }
    left -= length;
    from = { path[i].x, path[i].y };
  }
  return { path.back().x, path.back().y };
}

}  // namespace snake_ddqn
