// The map's and the planner's parameters (config/navigation.yaml): plain data, read and checked in one place.
#ifndef SNAKE_DDQN_RL_NAVIGATION_CONFIG_H
#define SNAKE_DDQN_RL_NAVIGATION_CONFIG_H

#include <yaml-cpp/yaml.h>

#include <string>

namespace snake_ddqn
{
/// The occupancy grid (occupancy_grid.h): where it lies, how fine, and how much one reading counts. Log-odds
/// are ln(p / (1 - p)) of a cell being occupied; 0 is unknown.
struct MappingConfig
{
  double resolution = 0.05;  ///< side of a cell [m]
  double origin_x = -4.0;    ///< the grid's lower-left corner in the world frame [m]
  double origin_y = -3.0;    ///< [m]
  double length = 8.0;       ///< along x [m] (the 6 x 4 m arena and a margin)
  double width = 6.0;        ///< along y [m]
  double hit_log_odds = 0.85;    ///< added where a ray ends on an obstacle (p = 0.7)
  double miss_log_odds = -0.4;   ///< added where a ray passed (p = 0.4)
  /// The clamp: however often a cell was seen, a change shows after a few readings. With the values here a
  /// cell seen free turns occupied after 2 hits, one an obstacle has left turns free after 6 misses.
  double min_log_odds = -1.0;
  double max_log_odds = 2.0;
  double occupied_log_odds = 0.5;  ///< at or above: occupied
  double free_log_odds = -0.3;     ///< at or below: free; in between: unknown

  /// Columns (along x) and rows (along y): the grid covers at least length x width.
  int columns() const;
  int rows() const;

  /// Throws ConfigError "mapping: key '<key>': value '<v>' is invalid: expected ..." for the rules between
  /// fields (min < free < 0 < occupied < max, at most kMaxMapCells cells) and for any field out
  /// of its table's range.
  void validate() const;
};

/// Most cells a map may have (a 100 x 100 m map at 5 cm has 4e6).
constexpr double kMaxMapCells = 4e6;

/// The global planner (global_planner.h): the snake's size and turning circle, the search's bins and bound.
struct PlannerConfig
{
  double half_width = 0.03;   ///< the snake's half width [m]
  double sway = 0.15;         ///< how far its serpentine gaits sway to either side of its path [m]
  double turn_radius = 0.75;  ///< the tightest circle it turns on (no reverse gait) [m]
  double step_length = 0.25;  ///< length of one motion primitive (a straight or an arc of turn_radius) [m]
  double position_bin = 0.1;  ///< side of a search bin in x and y [m]
  int heading_bins = 72;      ///< search bins of the heading over 360 deg (72: 5 deg)
  double goal_tolerance = 0.2;  ///< a plan ends within this of the goal [m]
  /// The search gives up after this many expanded states, never after a time: 7 times the 3-turn maze of
  /// docs/navigation.md, about 30 ms in the worst case.
  int max_expansions = 20000;
  double lookahead = 1.0;       ///< the local goal lies this far along the plan ahead of the head [m]

  /// Obstacles are grown by this [m]: half_width + sway.
  double inflation() const { return half_width + sway; }

  /// Throws ConfigError "planner: key '<key>': value '<v>' is invalid: expected ..." for a field out of its
  /// table's range or a step_length shorter than a bin's diagonal (an expansion would stay in its bin).
  void validate() const;
};

/// How the task follows the plan (navigator.h): when it plans again, and what it does when the snake makes
/// no progress along the plan.
struct FollowingConfig
{
  /// A plan is searched again when the head is farther than this from it (or, without a plan, has moved this
  /// far since the last search), besides whenever the map's occupied cells have changed [m].
  double replan_distance = 0.3;
  /// A recovery starts after this many actions in a row in which the way left to the goal along the plan did
  /// not shrink below its best by min_progress [1].
  int no_progress_actions = 10;
  double min_progress = 0.1;  ///< [m]
  /// A recovery steers towards a point `lookahead` to the side of the head where the scan sees more room,
  /// for this many actions, then plans again [1].
  int recovery_actions = 3;

  /// Throws ConfigError "following: key '<key>': value '<v>' is invalid: expected ..." for a field out of its
  /// table's range.
  void validate() const;
};

/// config/navigation.yaml: {enabled, mapping: {...}, planner: {...}, following: {...}}; absent keys keep the
/// defaults above. The `navigation` section of a run (run_config.h) is this file with overrides merged over it.
struct NavigationConfig
{
  /// The task steers by the plan: beta (Eq. 8) and the reward's beta term are taken towards the plan's
  /// lookahead point instead of the goal (snake_task.h). Off: the paper's task, bit for bit.
  bool enabled = false;
  MappingConfig mapping;
  PlannerConfig planner;
  FollowingConfig following;
};

/// Reads `enabled` and the three sections of `root`; unknown keys (with a "did you mean"), values out of range and
/// the rules between fields are ConfigErrors naming `source`, the key, the value and what was expected.
NavigationConfig navigationConfigFromYaml(const YAML::Node& root, const std::string& source);
NavigationConfig loadNavigationConfig(const std::string& path);
/// The values in effect, in the layout of navigation.yaml (what navigationConfigFromYaml reads back).
YAML::Node navigationConfigToYaml(const NavigationConfig& config);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_NAVIGATION_CONFIG_H
