// A lab's faults between the simulated snake and the controller that drives it: what a motion-capture
// system and the servos do to poses and commands (noise, latency, drops, a stream that stops, lag, a joint
// that stops following). Seeded and counted in physics steps, so a faulty lockstep run is as repeatable as
// a clean one; with every fault off a pose and a command pass unchanged, bit for bit.
#ifndef SNAKE_DDQN_SIM_LAB_FAULTS_H
#define SNAKE_DDQN_SIM_LAB_FAULTS_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
/// Every fault off by default. Times are rounded to whole physics steps (LabFaults::stepsOf).
struct LabFaultsConfig
{
  double pose_rate = 0.0;            ///< [Hz] of the motion capture, a whole divisor of the physics rate; 0: every step
  double pose_noise_position = 0.0;  ///< [m], standard deviation of the x and y errors (each)
  double pose_noise_yaw = 0.0;       ///< [rad], standard deviation of the yaw error
  double pose_latency = 0.0;         ///< [s] from a pose's stamp (its capture) to its arrival
  double pose_drop_rate = 0.0;       ///< [1], the probability that a pose never arrives
  double pose_stops_after = -1.0;    ///< [s] after the episode's start the stream stops; < 0: never
  double command_latency = 0.0;      ///< [s] from a command's arrival to the servos acting on it
  double servo_time_constant = 0.0;  ///< [s], first-order lag of each servo's target; 0: none
  int stuck_joint = -1;              ///< this joint (0 = at the head) stops following; -1: none
  double stuck_after = 0.0;          ///< [s] after the episode's start, it holds the target it had then
  std::uint64_t seed = 0;            ///< with the episode's seed, the noise's and the drops' draws

  bool anyPoseFault() const;
  bool anyCommandFault() const;
};

/// Reads `faults` (a mapping, or absent/null for none) with unknown keys refused; `joint_count` bounds
/// stuck_joint, `time_step` [s] (the physics step) the pose rate. Throws ConfigError naming the key, its
/// value and what was expected.
LabFaultsConfig labFaultsConfigFrom(ConfigReader& faults, int joint_count, double time_step);
/// The values in effect, as labFaultsConfigFrom reads them back.
YAML::Node labFaultsConfigToYaml(const LabFaultsConfig& config);

/// One planar pose as motion capture gives it: the head's position [m] and yaw [rad] in the world frame,
/// stamped with its capture: the physics steps since the episode's start, and the time [s] on the caller's
/// clock (passed through unchanged).
struct MeasuredPose
{
  long long step = 0;
  double time = 0.0;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// Joint targets as the servos act on them: model angles [rad] and velocities [rad/s], head first.
struct ServoTargets
{
  std::vector<double> positions, velocities;
};

class LabFaults
{
public:
  /// Throws std::invalid_argument for a time step that is not positive or a joint count below 1.
  LabFaults(const LabFaultsConfig& config, double time_step, int joint_count);

  /// A new episode: nothing in flight, the draws of `episode_seed`, the servos at `initial` (zero velocity).
  void reset(std::uint64_t episode_seed, const std::vector<double>& initial);

  /// The true pose now (its step is this episode's step count; steps in increasing order, one call each);
  /// returns the pose that arrives now, if any: with latency one captured earlier, with noise as measured,
  /// none between captures at a lower pose rate, when dropped or when the stream has stopped.
  std::optional<MeasuredPose> pose(const MeasuredPose& truth);

  /// A command arriving at physics step `step` of the episode (the servos act on it command_latency later).
  void command(long long step, const std::vector<double>& positions, const std::vector<double>& velocities);
  /// What the servos act on during physics step `step` (steps in increasing order, one call each): the
  /// latest command that has come through the latency, lagged, with the stuck joint held.
  ServoTargets servo(long long step);

  /// `seconds` in whole physics steps (rounded to the nearest).
  long long stepsOf(double seconds) const;

private:
  /// A capture's noise and drop; into the poses in flight unless dropped or stopped.
  void capture(const MeasuredPose& truth);
  struct PendingCommand
  {
    long long effective_step;
    std::vector<double> positions, velocities;
  };
  LabFaultsConfig config_;
  double time_step_;
  std::size_t joint_count_;
  std::mt19937_64 noise_rng_, drop_rng_;
  std::deque<MeasuredPose> poses_in_flight_;
  std::deque<PendingCommand> commands_in_flight_;
  ServoTargets commanded_;      ///< the latest command through the latency
  ServoTargets acting_;         ///< what the servos act on (lagged, stuck joint held)
  std::optional<double> stuck_angle_;  ///< the stuck joint's target once it stopped following [rad]
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_LAB_FAULTS_H
