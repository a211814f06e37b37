#include "snake_ddqn/rl/task/detection_channel.h"

#include <cmath>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
namespace
{
CameraSensingConfig validated(const CameraSensingConfig& config)
{
  TaskConfig task;
  task.camera_sensing = config;
  task.validate();
  return config;
}
}  // namespace

DetectionChannel::DetectionChannel(const CameraSensingConfig& config) : config_(validated(config)) {}

void DetectionChannel::reset(std::uint64_t episode_seed)
{
  drop_rng_.seed(streamSeed(episode_seed, kDetectionDropStream));
  in_flight_.clear();
}

std::optional<double> DetectionChannel::push(const GoalDetection& detection)
{
  const bool dropped = uniform01(drop_rng_) < config_.drop_probability;  // p = 1: always; p = 0: never
  std::optional<double> bearing_deg;
  if (!dropped && detection.visible && std::isfinite(detection.bearing))
    bearing_deg = wrapDegrees(detection.bearing * 180.0 / M_PI);
  in_flight_.push_back(bearing_deg);
  if (static_cast<int>(in_flight_.size()) <= config_.latency)
    return std::nullopt;
  const std::optional<double> delivered = in_flight_.front();
  in_flight_.pop_front();
  return delivered;
}

}  // namespace snake_ddqn
