// The paper's task: reach a random goal in an obstacle-free 4 x 6 m arena, state from beta (Eq. 8-11),
// reward Eq. 12.
#ifndef SNAKE_DDQN_SNAKE_TASK_H
#define SNAKE_DDQN_SNAKE_TASK_H

#include <functional>
#include <random>

#include "snake_ddqn/environment.h"
#include "snake_ddqn/snake_simulator.h"

namespace snake_ddqn
{
/// config/task.yaml (or the `task` section of the node parameters).
struct TaskConfig
{
  double arena_length = 6.0;         ///< along x [m]; the arena spans [-length/2, length/2]
  double arena_width = 4.0;          ///< along y [m]
  double goal_radius = 1.0;          ///< head within this distance of the goal ends the episode [m]
  double min_goal_distance = 2.0;    ///< start-to-goal distance at reset at least this [m]
  double start_margin = 0.5;         ///< start and goal kept this far inside the arena edge [m]
  double goal_reward = 100.0;        ///< Eq. 12, terminal
  double beta_penalty_scale = 20.0;  ///< Eq. 12: -1 - |beta / scale| with beta [deg]
};

/// SnakeTask implements Environment on the Bullet snake.
class SnakeTask : public Environment
{
public:
  SnakeTask(const TaskConfig& task, const SnakeConfig& snake, const GaitConfig& gaits, const TerrainConfig& terrain);

  int reset(std::uint64_t seed) override;
  StepResult step(int action) override;
  int observe() const override;
  int stateCount() const override { return 121; }
  int actionCount() const override { return kGaitCount; }

  double beta() const;  ///< [deg] in [-180, 180]
  double goalX() const { return goal_x_; }  ///< [m]
  double goalY() const { return goal_y_; }  ///< [m]
  double distanceToGoal() const;            ///< head to goal [m]
  const SnakeSimulator& simulator() const { return simulator_; }
  const TaskConfig& config() const { return config_; }
  /// Called after every physics step of an action (display, throttled by the caller).
  void setPhysicsStepObserver(std::function<void(const SnakeWorld&)> observer) { observer_ = std::move(observer); }

private:
  TaskConfig config_;
  SnakeSimulator simulator_;
  double goal_x_ = 0.0;
  double goal_y_ = 0.0;
  std::function<void(const SnakeWorld&)> observer_;
};

TaskConfig taskConfigFromYaml(const YAML::Node& root, const std::string& source);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SNAKE_TASK_H
