// A plan from the head to the goal over the occupancy grid that a snake can follow: no reverse gait, no
// turn tighter than its turning circle, obstacles grown by its half width and sway, unknown cells passable.
//
// The search is a hybrid A* over (x, y, heading): from each state three motion primitives of step_length,
// a straight and an arc of turn_radius to either side, kept when every point along them lies in a
// passable cell; a state per (x, y, heading) bin. Its heuristic is the 8-connected grid distance to the goal
// around the grown obstacles (a Dijkstra from the goal once per plan), which also proves "no path" at once
// when the head's cell cannot reach the goal at all. Ties go to the state found first, so the same map,
// head and goal give the same plan bit for bit; it is bounded by expansions, never by time.
#ifndef SNAKE_DDQN_RL_GLOBAL_PLANNER_H
#define SNAKE_DDQN_RL_GLOBAL_PLANNER_H

#include <vector>

#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// A pose on a plan: position [m] and heading [rad] in [-pi, pi], world frame.
struct PathPose
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  bool operator==(const PathPose& other) const { return x == other.x && y == other.y && yaw == other.yaw; }
};

enum class PlanStatus : int
{
  FOUND = 0,            ///< a plan that ends within goal_tolerance of the goal
  NO_PATH = 1,          ///< proved: no plan exists on this map (every reachable state expanded, or the goal or
                        ///< the head cut off from each other in the grid, or the head outside the map)
  EXPANSION_LIMIT = 2,  ///< max_expansions states expanded without reaching the goal
};
const char* planStatusName(PlanStatus status);  ///< "found" | "no_path" | "expansion_limit"

struct Plan
{
  PlanStatus status = PlanStatus::NO_PATH;
  /// FOUND: from the head's pose to the plan's end near the goal, a pose at most one grid cell after the
  /// one before (each primitive cut into equal pieces); otherwise empty.
  std::vector<PathPose> poses;
  int expansions = 0;  ///< states the search expanded [1]
  /// Not FOUND, though the head's cell reaches the goal around the grown obstacles in the grid (a way the
  /// turning circle does not allow, or not within max_expansions): that grid path, from the head down the
  /// grid distance, 8-connected through cell centres, each pose heading along its step; otherwise empty.
  /// A way out of a dead end the snake has entered, where no arc of turn_radius leads.
  std::vector<PathPose> grid_path;

  bool found() const { return status == PlanStatus::FOUND; }
};

/// The planner. Stateless between plans: plan() depends on its arguments and the config only.
class GlobalPlanner
{
public:
  /// Throws ConfigError for a config that PlannerConfig::validate refuses.
  explicit GlobalPlanner(const PlannerConfig& config);

  /// A plan over `grid` from `head` to `goal`. Poses must stay inside the grid; a cell is blocked when its
  /// centre lies within inflation() + half a cell of an occupied cell's centre (the occupied cell's extent
  /// and the snake's half width and sway). A head that starts inside the grown band may leave it: the
  /// plan's first poses may cross grown cells (and the head's own cell, even occupied), until it is out.
  Plan plan(const OccupancyGrid& grid, const HeadPose& head, const PlanePoint& goal) const;

  /// Per cell of `grid` (row-major, as OccupancyGrid indexes them): true where plan() treats it as blocked.
  std::vector<bool> blockedCells(const OccupancyGrid& grid) const;

  const PlannerConfig& config() const { return config_; }

private:
  PlannerConfig config_;
};

/// The point `distance` [m] along `path` beyond the point of the path nearest to `head` (the first one of
/// equal distance), or the path's last point when less than `distance` is left. Throws
/// std::invalid_argument for an empty path or a negative distance.
PlanePoint lookaheadPoint(const std::vector<PathPose>& path, const PlanePoint& head, double distance);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_GLOBAL_PLANNER_H
