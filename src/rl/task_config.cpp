#include "snake_ddqn/rl/task_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace snake_ddqn
{
namespace
{
[[noreturn]] void failTask(const std::string& key, double value, const std::string& expected)
{
  std::ostringstream v;
  v << value;
  throw ConfigError("task: key '" + key + "': value '" + v.str() + "' is invalid: expected " + expected);
}
}  // namespace

void TaskConfig::validate() const
{
  if (!(arena_length > 0.0))
    failTask("arena_length", arena_length, "a positive length [m]");
  if (!(arena_width > 0.0))
    failTask("arena_width", arena_width, "a positive length [m]");
  if (!(start_margin >= 0.0) || 2.0 * start_margin >= std::min(arena_length, arena_width))
    failTask("start_margin", start_margin, "in [0, min(arena_length, arena_width) / 2) [m]");
  const double usable_x = arena_length - 2.0 * start_margin;
  const double usable_y = arena_width - 2.0 * start_margin;
  // Rejection sampling of the goal needs a reasonable chance of success: keep the distance below 90 % of
  // the usable diagonal.
  const double max_distance = 0.9 * std::hypot(usable_x, usable_y);
  if (!(min_goal_distance >= 0.0) || min_goal_distance > max_distance)
  {
    std::ostringstream range;
    range << "in [0, " << max_distance << "] (90 % of the diagonal inside start_margin) [m]";
    failTask("min_goal_distance", min_goal_distance, range.str());
  }
  if (!(goal_radius > 0.0))
    failTask("goal_radius", goal_radius, "a positive distance [m]");
  if (!(beta_penalty_scale > 0.0))
    failTask("beta_penalty_scale", beta_penalty_scale, "a positive angle [deg]");
  if (!std::isfinite(goal_reward))
    failTask("goal_reward", goal_reward, "a finite reward");
}

TaskConfig taskConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader r(root, source);
  TaskConfig c;
  c.arena_length = r.getDouble("arena_length", c.arena_length, 0.1, 1000.0);
  c.arena_width = r.getDouble("arena_width", c.arena_width, 0.1, 1000.0);
  c.goal_radius = r.getDouble("goal_radius", c.goal_radius, 0.01, 100.0);
  c.min_goal_distance = r.getDouble("min_goal_distance", c.min_goal_distance, 0.0, 1000.0);
  c.start_margin = r.getDouble("start_margin", c.start_margin, 0.0, 100.0);
  c.goal_reward = r.getDouble("goal_reward", c.goal_reward, -1e6, 1e6);
  c.beta_penalty_scale = r.getDouble("beta_penalty_scale", c.beta_penalty_scale, 1e-6, 1e6);
  r.finish();
  try
  {
    c.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

TaskConfig loadTaskConfig(const std::string& path)
{
  return taskConfigFromYaml(loadYamlFile(path), path);
}

}  // namespace snake_ddqn
