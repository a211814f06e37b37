// Commanded joint angles of the three gaits, continuous across gait switches.
#ifndef SNAKE_DDQN_SIM_GAIT_GENERATOR_H
#define SNAKE_DDQN_SIM_GAIT_GENERATOR_H

#include <string>
#include <vector>

#include "snake_ddqn/sim/snake_config.h"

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
/// on a switch the wave parameters blend (smoothstep) from wherever they are over `transition_time`, so
/// the command never jumps: amplitudes and offsets that shrink do so in the first half, those that grow
/// in the second half (the body straightens before the vertical wave lifts it), the others throughout.
/// After reset() the first gait ramps up from a straight body the same way.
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
  /// The gait selected last (RECTILINEAR after reset()).
  Gait currentGait() const { return current_; }
  /// True if joint k (0 = next to the head) belongs to the pitch group, else to the yaw group.
  bool isPitchJoint(int k) const;

private:
  /// The wave parameters in effect at time `t`: a smooth blend from `from_*` to `to_*`.
  void blended(double t, SerpenoidWave& pitch, SerpenoidWave& yaw) const;

  GaitConfig config_;
  int joint_count_;
  bool first_joint_is_pitch_;
  SerpenoidWave from_pitch_, from_yaw_;  ///< parameters at the last switch
  SerpenoidWave to_pitch_, to_yaw_;      ///< parameters of the selected gait
  double switch_time_ = 0.0;             ///< gait time of the last select() [s]
  bool has_gait_ = false;                ///< false until the first select() after reset()
  Gait current_ = Gait::RECTILINEAR;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_GAIT_GENERATOR_H
