#include "snake_ddqn/rl/snake_task.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/random_utils.h"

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

SnakeTask::SnakeTask(const TaskConfig& task, const SnakeConfig& snake, const GaitConfig& gaits,
                     const TerrainConfig& terrain)
  : config_(task), simulator_(snake, gaits, terrain)
{
  config_.validate();
  if (static_cast<int>(gaits.gaits.size()) != kGaitCount)
    throw ConfigError("SnakeTask: the gait config defines " + std::to_string(gaits.gaits.size()) +
                      " gaits: expected " + std::to_string(kGaitCount) + " (the action space)");
}

Observation SnakeTask::reset(std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  const double half_x = config_.arena_length / 2.0 - config_.start_margin;
  const double half_y = config_.arena_width / 2.0 - config_.start_margin;
  const double x = uniformReal(rng, -half_x, half_x);
  const double y = uniformReal(rng, -half_y, half_y);
  const double yaw = uniformReal(rng, -M_PI, M_PI);
  simulator_.reset(x, y, yaw);
  const double hx = simulator_.world().headX();
  const double hy = simulator_.world().headY();
  // The goal (the paper's plant): uniform in the arena, at least min_goal_distance from the head.
  constexpr int kMaxTries = 100000;
  for (int attempt = 0;; ++attempt)
  {
    goal_x_ = uniformReal(rng, -half_x, half_x);
    goal_y_ = uniformReal(rng, -half_y, half_y);
    if (std::hypot(goal_x_ - hx, goal_y_ - hy) >= config_.min_goal_distance)
      break;
    if (attempt > kMaxTries)
      throw std::runtime_error("SnakeTask::reset: no goal at least min_goal_distance from the start");
  }
  last_beta_ = beta();
  last_bin_ = betaToBin(last_beta_);
  return Observation(last_bin_);
}

StepResult SnakeTask::step(int action)
{
  if (action < 0 || action >= kGaitCount)
    throw std::out_of_range("SnakeTask::step: action " + std::to_string(action) + " outside 0.." +
                            std::to_string(kGaitCount - 1));
  StepResult result;
  const bool ok = simulator_.executeAction(static_cast<Gait>(action), observer_);
  const double b = beta();
  if (!ok || !std::isfinite(b) || !std::isfinite(distanceToGoal()))
  {
    // The state is meaningless after a blow-up: report the last valid state; the trainer ends the episode
    // and does not store this transition.
    result.failed = true;
    result.next_observation = Observation(last_bin_);
    result.reward = stepReward(last_beta_, config_.beta_penalty_scale);
    return result;
  }
  last_beta_ = b;
  last_bin_ = betaToBin(b);
  result.next_observation = Observation(last_bin_);
  if (distanceToGoal() <= config_.goal_radius)
  {
    result.terminated = true;
    result.reward = config_.goal_reward;
  }
  else
  {
    result.reward = stepReward(b, config_.beta_penalty_scale);
  }
  return result;
}

Observation SnakeTask::observe() const
{
  return Observation(last_bin_);
}

EnvironmentInfo SnakeTask::info() const
{
  EnvironmentInfo info;
  info.sim_time = simTime();
  info.beta_deg = beta();
  info.goal_distance = distanceToGoal();
  return info;
}

double SnakeTask::beta() const
{
  const SnakeWorld& w = simulator_.world();
  return computeBeta(w.headX(), w.headY(), w.headYaw(), goal_x_, goal_y_);
}

double SnakeTask::distanceToGoal() const
{
  const SnakeWorld& w = simulator_.world();
  return std::hypot(goal_x_ - w.headX(), goal_y_ - w.headY());
}

double SnakeTask::simTime() const
{
  return simulator_.world().time();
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
