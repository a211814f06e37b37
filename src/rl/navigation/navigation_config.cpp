#include "snake_ddqn/rl/navigation/navigation_config.h"

#include <cmath>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{
/// Coordinates and sizes of a map [m]: far beyond any arena.
constexpr double kMaxCoordinate = 1000.0;
/// Largest log-odds step or clamp: p = 1 - 5e-5; beyond it a cell never changes again.
constexpr double kMaxLogOdds = 10.0;

const FieldTable<MappingConfig>& mappingFields()
{
  using M = MappingConfig;
  static const FieldTable<M> table = {
    field("resolution", &M::resolution, 0.001, 10.0, "m", "side of a cell"),
    field("origin_x", &M::origin_x, -kMaxCoordinate, kMaxCoordinate, "m", "lower-left corner in the world frame"),
    field("origin_y", &M::origin_y, -kMaxCoordinate, kMaxCoordinate, "m", "lower-left corner in the world frame"),
    field("length", &M::length, 0.001, kMaxCoordinate, "m", "along x"),
    field("width", &M::width, 0.001, kMaxCoordinate, "m", "along y"),
    field("hit_log_odds", &M::hit_log_odds, 1e-6, kMaxLogOdds, "", "added where a ray ends on an obstacle"),
    field("miss_log_odds", &M::miss_log_odds, -kMaxLogOdds, -1e-6, "", "added where a ray passed"),
    field("min_log_odds", &M::min_log_odds, -kMaxLogOdds, 0.0, "", "clamp below"),
    field("max_log_odds", &M::max_log_odds, 0.0, kMaxLogOdds, "", "clamp above"),
    field("occupied_log_odds", &M::occupied_log_odds, -kMaxLogOdds, kMaxLogOdds, "", "at or above: occupied"),
    field("free_log_odds", &M::free_log_odds, -kMaxLogOdds, kMaxLogOdds, "", "at or below: free"),
  };
  return table;
}

const FieldTable<PlannerConfig>& plannerFields()
{
  using P = PlannerConfig;
  static const FieldTable<P> table = {
    field("half_width", &P::half_width, 0.0, 10.0, "m", "the snake's half width"),
    field("sway", &P::sway, 0.0, 10.0, "m", "its gaits' sway to either side of its path"),
    field("turn_radius", &P::turn_radius, 0.01, 100.0, "m", "the tightest circle it turns on"),
    field("step_length", &P::step_length, 0.001, 100.0, "m", "one motion primitive"),
    field("position_bin", &P::position_bin, 0.001, 10.0, "m", "search bin in x and y"),
    field("heading_bins", &P::heading_bins, 4, 3600, "", "search bins of the heading over 360 deg"),
    field("goal_tolerance", &P::goal_tolerance, 0.001, 100.0, "m", "a plan ends within this of the goal"),
    field("max_expansions", &P::max_expansions, 1, 100000000, "", "expanded states before the search gives up"),
    field("lookahead", &P::lookahead, 0.0, 100.0, "m", "the local goal's distance along the plan"),
  };
  return table;
}

const FieldTable<FollowingConfig>& followingFields()
{
  using F = FollowingConfig;
  static const FieldTable<F> table = {
    field("replan_distance", &F::replan_distance, 0.0, 100.0, "m", "the head this far off the plan: plan again"),
    field("no_progress_actions", &F::no_progress_actions, 1, 100000, "", "actions without progress before a recovery"),
    field("min_progress", &F::min_progress, 0.0, 100.0, "m", "what counts as progress along the plan"),
    field("recovery_actions", &F::recovery_actions, 1, 100000, "", "actions a recovery steers to the side"),
  };
  return table;
}

const FieldTable<NavigationConfig>& navigationFields()
{
  using N = NavigationConfig;
  static const FieldTable<N> table = {
    field("enabled", &N::enabled, "steer beta by the plan's lookahead point instead of the goal"),
  };
  return table;
}

[[noreturn]] void fail(const std::string& section, const std::string& key, double value, const std::string& expected)
{
  throw ConfigError(section + ": key '" + key + "': value '" + doubleToYamlText(value) + "' is invalid: expected " +
                    expected);
}

/// Cells along a side of `size` [m] at `resolution` [m]: enough to cover it (a size a hair above a whole
/// number of cells, from the text of a decimal, adds none).
int cellsAlong(double size, double resolution)
{
  return static_cast<int>(std::ceil(size / resolution - 1e-9));
}
}  // namespace

int MappingConfig::columns() const
{
  return cellsAlong(length, resolution);
}

int MappingConfig::rows() const
{
  return cellsAlong(width, resolution);
}

void MappingConfig::validate() const
{
  checkFields("mapping", mappingFields(), *this);
  const double cells = static_cast<double>(columns()) * rows();
  if (cells > kMaxMapCells)
    fail("mapping", "resolution", resolution,
         "a cell large enough for at most " + doubleToYamlText(kMaxMapCells) + " cells over length x width (" +
             doubleToYamlText(length) + " x " + doubleToYamlText(width) + " m)");
  // 0 (never seen) must read unknown, and the clamp must leave both states reachable.
  if (!(min_log_odds < free_log_odds && free_log_odds < 0.0))
    fail("mapping", "free_log_odds", free_log_odds,
         "in (min_log_odds, 0) = (" + doubleToYamlText(min_log_odds) + ", 0)");
  if (!(0.0 < occupied_log_odds && occupied_log_odds < max_log_odds))
    fail("mapping", "occupied_log_odds", occupied_log_odds,
         "in (0, max_log_odds) = (0, " + doubleToYamlText(max_log_odds) + ")");
}

void PlannerConfig::validate() const
{
  checkFields("planner", plannerFields(), *this);
  const double diagonal = position_bin * std::sqrt(2.0);
  if (!(step_length > diagonal))
    fail("planner", "step_length", step_length,
         "longer than a position_bin's diagonal (" + doubleToYamlText(diagonal) + " m)");
}

void FollowingConfig::validate() const
{
  checkFields("following", followingFields(), *this);
}

NavigationConfig navigationConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader reader(root, source);
  NavigationConfig config;
  readFields(reader, navigationFields(), config);
  readChildFields(reader, "mapping", mappingFields(), config.mapping);
  readChildFields(reader, "planner", plannerFields(), config.planner);
  readChildFields(reader, "following", followingFields(), config.following);
  reader.finish();
  validateFrom(source, config.mapping);
  validateFrom(source, config.planner);
  validateFrom(source, config.following);
  return config;
}

NavigationConfig loadNavigationConfig(const std::string& path)
{
  return navigationConfigFromYaml(loadYamlFile(path), path);
}

YAML::Node navigationConfigToYaml(const NavigationConfig& config)
{
  YAML::Node node = fieldsToYaml(navigationFields(), config);
  node["mapping"] = fieldsToYaml(mappingFields(), config.mapping);
  node["planner"] = fieldsToYaml(plannerFields(), config.planner);
  node["following"] = fieldsToYaml(followingFields(), config.following);
  return node;
}

}  // namespace snake_ddqn
