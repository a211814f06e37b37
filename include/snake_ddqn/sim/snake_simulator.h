// The snake world driven by the gait generator: one call executes one action (one gait for a fixed time).
#ifndef SNAKE_DDQN_SIM_SNAKE_SIMULATOR_H
#define SNAKE_DDQN_SIM_SNAKE_SIMULATOR_H

#include <functional>

#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/sim/snake_world.h"

namespace snake_ddqn
{
/// Runs gaits on a SnakeWorld. Owns both; the gait clock and the world clock are the same.
class SnakeSimulator
{
public:
  SnakeSimulator(const SnakeConfig& snake, const GaitConfig& gaits, const TerrainConfig& terrain);

  /// Straight snake at rest, head at (x, y) [m], heading `yaw` [rad]; the gait generator restarts.
  void reset(double x, double y, double yaw);
  /// Executes `gait` for GaitConfig::action_duration of simulated time. `on_physics_step`, if set, is
  /// called after every physics step (for display). Returns false if the physics blew up (then stops early).
  bool executeAction(Gait gait, const std::function<void(const SnakeWorld&)>& on_physics_step = {});

  const SnakeWorld& world() const { return world_; }
  SnakeWorld& world() { return world_; }
  const GaitGenerator& gaitGenerator() const { return gaits_; }
  /// Physics steps per action.
  int stepsPerAction() const { return steps_per_action_; }

private:
  SnakeWorld world_;
  GaitGenerator gaits_;
  int steps_per_action_;
  std::vector<double> command_;       ///< commanded angles at the step's start [rad]
  std::vector<double> command_next_;  ///< ... and at its end [rad]
  std::vector<double> velocity_;      ///< feed-forward joint velocities [rad/s]
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_SNAKE_SIMULATOR_H
