// The map and the plan as a task or a robot controller uses them, once per action: the head's scan goes into
// the occupancy grid, the plan is searched again when it may have changed, and the local goal is the plan's
// lookahead point (without a plan the grid path's, or the goal itself when there is none either); no progress
// along the plan for a while starts a recovery. Deterministic: the same scans, poses and goal give the same local goals, counts included.
#ifndef SNAKE_DDQN_RL_NAVIGATOR_H
#define SNAKE_DDQN_RL_NAVIGATOR_H

#include <cstdint>
#include <vector>

#include "snake_ddqn/rl/navigation/global_planner.h"
#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// What the navigator did in an episode.
struct NavigationCounts
{
  int plans = 0;             ///< searches run (the first one included) [1]
  /// Local goals that were the goal itself for want of a plan (the episode's start and each action) [1].
  int fallback_actions = 0;
  int recoveries = 0;        ///< recoveries started [1]
  /// Local goals on the grid path for want of a plan the turning circle allows (Plan::grid_path) [1].
  int grid_path_actions = 0;
};

/// The map, the planner and the plan of one episode.
class Navigator
{
public:
  /// `sensor` and `sensor_offset` [m] as OccupancyGrid takes them. Throws ConfigError for a config that its
  /// validate() functions refuse.
  Navigator(const NavigationConfig& config, const RangeSensorConfig& sensor, double sensor_offset);

  /// An episode's start towards `goal`: the map empty, then the first scan from `head`, a plan.
  void reset(const HeadPose& head, const std::vector<double>& ranges, const PlanePoint& goal);
  /// After an action: the scan from `head` into the map; a new search when the map's occupied cells changed
  /// since the last one, the head is more than replan_distance from the plan (without a plan: has moved that
  /// far since the search that found none), or a recovery just ended; then the local goal.
  /// A recovery starts after no_progress_actions actions in a row in which the way left (along the route, the
  /// plan or else the grid path, from its pose nearest the head, then straight to the goal; without either the
  /// straight distance) did not go
  /// below its best since the last search by min_progress (so, with a search at almost every action, one
  /// action's progress must reach min_progress): for recovery_actions actions the local goal is a
  /// point `lookahead` to the side of the head whose half of the scan sees more room (the left on a tie).
  void update(const HeadPose& head, const std::vector<double>& ranges);

  /// Where beta is taken to now: the lookahead point on the plan (or the grid path), the recovery's point, or
  /// the goal.
  const PlanePoint& localGoal() const { return local_goal_; }
  const Plan& plan() const { return plan_; }  ///< of the last search
  const OccupancyGrid& grid() const { return grid_; }
  const NavigationCounts& counts() const { return counts_; }
  bool recovering() const { return recovery_left_ > 0; }
  const NavigationConfig& config() const { return config_; }

private:
  void search(const HeadPose& head);
  /// What the local goal follows: the plan's poses when one was found, else its grid path (maybe empty).
  const std::vector<PathPose>& route() const { return plan_.found() ? plan_.poses : plan_.grid_path; }
  /// The way left to the goal from `head` along the route [m], and the head's distance from the route.
  double wayLeft(const HeadPose& head, double* off_plan) const;
  /// The recovery's point: `lookahead` from the head, square to its heading on recovery_side_.
  PlanePoint recoveryPoint(const HeadPose& head) const;
  /// Counts this action's progress; true when it starts a recovery (local_goal_ then set).
  bool startRecovery(const HeadPose& head, const std::vector<double>& ranges);
  /// The local goal from the route (the grid path or the goal itself counted).
  void followPlan(const HeadPose& head);

  NavigationConfig config_;
  OccupancyGrid grid_;
  GlobalPlanner planner_;
  PlanePoint goal_;
  Plan plan_;
  std::vector<double> remaining_;  ///< per pose of route(): the way from it to the goal [m]
  std::uint64_t planned_revision_ = 0;  ///< the grid's occupiedRevision() at the last search
  HeadPose searched_from_;              ///< the head at the last search
  double best_way_left_ = 0.0;          ///< since the last search [m]
  int actions_without_progress_ = 0;
  int recovery_left_ = 0;               ///< actions of the running recovery still to come
  int recovery_side_ = 1;               ///< +1 left, -1 right
  PlanePoint local_goal_;
  NavigationCounts counts_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_NAVIGATOR_H
