// Commanded joint angles of the three gaits, continuous across gait switches.
#ifndef SNAKE_DDQN_GAIT_GENERATOR_H
#define SNAKE_DDQN_GAIT_GENERATOR_H

#include <vector>

#include "snake_ddqn/snake_config.h"

namespace snake_ddqn
{
/// Index of an action in the action space (the order of GaitConfig::gaits).
enum class Gait : int
{
  RECTILINEAR = 0,
  LEFT_SERPENTINE = 1,
  RIGHT_SERPENTINE = 2
};
constexpr int kGaitCount = 3;
const char* gaitName(Gait gait);
/// Throws ConfigError naming the known gaits when `name` is unknown.
Gait gaitFromName(const std::string& name);

/// Turns (gait, time) into commanded joint angles [rad]. The gait clock runs continuously across actions;
/// on a switch the wave parameters blend from the previous gait over `transition_time`, so the command
/// never jumps.
class GaitGenerator
{
public:
  GaitGenerator(const GaitConfig& config, int joint_count, bool first_joint_is_pitch);

  /// Starts executing `gait` at gait time `t` [s].
  void select(Gait gait, double t);
  /// Commanded angles of all joints at gait time `t` [s] (t >= the last select time).
  void command(double t, std::vector<double>& angles) const;
  /// Returns the generator to its initial state (no previous gait, straight body).
  void reset();

  const GaitConfig& config() const { return config_; }

private:
  GaitConfig config_;
  int joint_count_;
  bool first_joint_is_pitch_;
  // ... implementation state (previous and current gait, switch time)
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_GAIT_GENERATOR_H
