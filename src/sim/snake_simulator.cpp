// The snake world driven by the gait generator.
#include "snake_ddqn/sim/snake_simulator.h"

#include <cmath>
#include <string>

namespace snake_ddqn
{
SnakeSimulator::SnakeSimulator(const SnakeConfig& snake, const GaitConfig& gaits, const TerrainConfig& terrain)
  : world_(snake, terrain)
  , gaits_(gaits, snake.jointCount(), snake.body.first_joint_is_pitch)
  , steps_per_action_(static_cast<int>(std::lround(gaits.action_duration / snake.physics.time_step)))
{
  if (steps_per_action_ < 1)
    throw ConfigError("SnakeSimulator: action_duration " + std::to_string(gaits.action_duration) +
                      " s is shorter than one physics step of " + std::to_string(snake.physics.time_step) + " s");
}

void SnakeSimulator::reset(double x, double y, double yaw)
{
  world_.reset(x, y, yaw);
  gaits_.reset();
}

bool SnakeSimulator::executeAction(Gait gait, const std::function<void(const SnakeWorld&)>& on_physics_step)
{
  const double dt = world_.snakeConfig().physics.time_step;
  gaits_.select(gait, world_.time());
  for (int n = 0; n < steps_per_action_; ++n)
  {
    if (world_.blownUp())
      return false;
    // Servo target: the command now, with the command's rate over the coming step as feed-forward.
    const double t = world_.time();
    gaits_.command(t, command_);
    gaits_.command(t + dt, command_next_);
    velocity_.resize(command_.size());
    for (std::size_t k = 0; k < command_.size(); ++k)
      velocity_[k] = (command_next_[k] - command_[k]) / dt;
    world_.setJointTargets(command_, velocity_);
    world_.step();
    if (on_physics_step)
      on_physics_step(world_);
  }
  return !world_.blownUp();
}

}  // namespace snake_ddqn
