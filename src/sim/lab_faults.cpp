#include "snake_ddqn/sim/lab_faults.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/common/config_fields.h"
#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
namespace
{
const FieldTable<LabFaultsConfig>& labFaultsFields()
{
  using F = LabFaultsConfig;
  static const FieldTable<F> table = {
    field("pose_rate", &F::pose_rate, 0.0, 1e6, "Hz", "of the motion capture, dividing the physics rate; 0: every step"),
    field("pose_noise_position", &F::pose_noise_position, 0.0, 1.0, "m", "standard deviation of x and y, each"),
    field("pose_noise_yaw", &F::pose_noise_yaw, 0.0, M_PI, "rad", "standard deviation of the yaw"),
    field("pose_latency", &F::pose_latency, 0.0, 10.0, "s", "from a pose's capture to its arrival"),
    field("pose_drop_rate", &F::pose_drop_rate, 0.0, 1.0, "", "probability that a pose never arrives"),
    field("pose_stops_after", &F::pose_stops_after, -1.0, 1e6, "s", "the stream stops then; -1: never"),
    field("command_latency", &F::command_latency, 0.0, 10.0, "s", "from a command's arrival to the servos"),
    field("servo_time_constant", &F::servo_time_constant, 0.0, 10.0, "s", "first-order lag; 0: none"),
    field("stuck_joint", &F::stuck_joint, -1, 1000, "", "joint that stops following (0 at the head); -1: none"),
    field("stuck_after", &F::stuck_after, 0.0, 1e6, "s", "when it stops, after the episode's start"),
    field("seed", &F::seed, 0, 9007199254740991LL, "", "with the episode's seed, the noise and drop draws"),
  };
  return table;
}

// The generator streams of one episode's draws (streamSeed), separate so that one fault's draws do not
// move when another fault is switched on.
constexpr std::uint64_t kNoiseStream = 1;
constexpr std::uint64_t kDropStream = 2;
}  // namespace

bool LabFaultsConfig::anyPoseFault() const
{
  return pose_rate > 0.0 || pose_noise_position > 0.0 || pose_noise_yaw > 0.0 || pose_latency > 0.0 || pose_drop_rate > 0.0 ||
         pose_stops_after >= 0.0;
}

bool LabFaultsConfig::anyCommandFault() const
{
  return command_latency > 0.0 || servo_time_constant > 0.0 || stuck_joint >= 0;
}

LabFaultsConfig labFaultsConfigFrom(ConfigReader& faults, int joint_count, double time_step)
{
  LabFaultsConfig config;
  readFields(faults, labFaultsFields(), config);
  if (config.pose_rate > 0.0)
  {
    std::ostringstream physics_rate;
    physics_rate << std::setprecision(6) << 1.0 / time_step;
    const double steps_per_pose = 1.0 / (config.pose_rate * time_step);
    if (steps_per_pose < 1.0 - 1e-9 || std::abs(steps_per_pose - std::round(steps_per_pose)) > 1e-6)
      faults.fail("pose_rate", doubleToYamlText(config.pose_rate),
                  "0 (every physics step) or the physics rate (" + physics_rate.str() +
                      " Hz) divided by a whole number");
  }
  if (config.stuck_joint >= joint_count)
    faults.fail("stuck_joint", std::to_string(config.stuck_joint),
                "-1 (none) or a joint of the snake, 0 to " + std::to_string(joint_count - 1));
  faults.finish();
  return config;
}

YAML::Node labFaultsConfigToYaml(const LabFaultsConfig& config)
{
  return fieldsToYaml(labFaultsFields(), config);
}

LabFaults::LabFaults(const LabFaultsConfig& config, double time_step, int joint_count)
  : config_(config), time_step_(time_step), joint_count_(static_cast<std::size_t>(joint_count))
{
  if (!(time_step > 0.0))
    throw std::invalid_argument("LabFaults: the time step must be positive");
  if (joint_count < 1)
    throw std::invalid_argument("LabFaults: at least one joint");
  checkFields("LabFaults", labFaultsFields(), config_);
  reset(0, std::vector<double>(joint_count_, 0.0));
}

long long LabFaults::stepsOf(double seconds) const
{
  return std::llround(seconds / time_step_);
}

void LabFaults::reset(std::uint64_t episode_seed, const std::vector<double>& initial)
{
  if (initial.size() != joint_count_)
    throw std::invalid_argument("LabFaults::reset: one angle per joint");
  const std::uint64_t seed = splitMix64(config_.seed) ^ episode_seed;
  noise_rng_.seed(streamSeed(seed, kNoiseStream));
  drop_rng_.seed(streamSeed(seed, kDropStream));
  poses_in_flight_.clear();
  commands_in_flight_.clear();
  commanded_ = ServoTargets{ initial, std::vector<double>(joint_count_, 0.0) };
  acting_ = commanded_;
  stuck_angle_.reset();
}

std::optional<MeasuredPose> LabFaults::pose(const MeasuredPose& truth)
{
  if (!config_.anyPoseFault())
    return truth;
  const bool captured = config_.pose_rate <= 0.0 || truth.step % stepsOf(1.0 / config_.pose_rate) == 0;
  // Every capture draws its noise and its drop, whether it arrives or not: the draws of a capture do not
  // depend on what was dropped before.
  if (captured)
    capture(truth);
  // A fixed latency keeps the stream in order: at most one capture arrives per step.
  const long long latency = stepsOf(config_.pose_latency);
  std::optional<MeasuredPose> arrived;
  while (!poses_in_flight_.empty() && poses_in_flight_.front().step + latency <= truth.step)
  {
    arrived = poses_in_flight_.front();
    poses_in_flight_.pop_front();
  }
  return arrived;
}

void LabFaults::capture(const MeasuredPose& truth)
{
  MeasuredPose measured = truth;
  const double dx = standardNormal(noise_rng_), dy = standardNormal(noise_rng_), dyaw = standardNormal(noise_rng_);
  measured.x += config_.pose_noise_position * dx;
  measured.y += config_.pose_noise_position * dy;
  measured.yaw = wrapRadians(measured.yaw + config_.pose_noise_yaw * dyaw);
  const bool dropped = uniform01(drop_rng_) < config_.pose_drop_rate;
  const bool stopped = config_.pose_stops_after >= 0.0 && truth.step >= stepsOf(config_.pose_stops_after);
  if (!dropped && !stopped)
    poses_in_flight_.push_back(measured);
}

void LabFaults::command(long long step, const std::vector<double>& positions, const std::vector<double>& velocities)
{
  if (positions.size() != joint_count_ || velocities.size() != joint_count_)
    throw std::invalid_argument("LabFaults::command: one position and one velocity per joint");
  commands_in_flight_.push_back({ step + stepsOf(config_.command_latency), positions, velocities });
}

ServoTargets LabFaults::servo(long long step)
{
  while (!commands_in_flight_.empty() && commands_in_flight_.front().effective_step <= step)
  {
    commanded_.positions = std::move(commands_in_flight_.front().positions);
    commanded_.velocities = std::move(commands_in_flight_.front().velocities);
    commands_in_flight_.pop_front();
  }
  if (config_.servo_time_constant > 0.0)
  {
    // The exact discretisation of dx/dt = (target - x) / tau over one step; the velocity the lagged
    // target's own rate over the step.
    const double blend = 1.0 - std::exp(-time_step_ / config_.servo_time_constant);
    for (std::size_t k = 0; k < joint_count_; ++k)
    {
      const double next = acting_.positions[k] + blend * (commanded_.positions[k] - acting_.positions[k]);
      acting_.velocities[k] = (next - acting_.positions[k]) / time_step_;
      acting_.positions[k] = next;
    }
  }
  else
  {
    acting_ = commanded_;
  }
  if (config_.stuck_joint >= 0 && step >= stepsOf(config_.stuck_after))
  {
    const std::size_t joint = static_cast<std::size_t>(config_.stuck_joint);
    if (!stuck_angle_)
      stuck_angle_ = acting_.positions[joint];
    acting_.positions[joint] = *stuck_angle_;
    acting_.velocities[joint] = 0.0;
  }
  return acting_;
}

}  // namespace snake_ddqn
