// Camera sensing's channel from the goal detector to the observation: each frame's detection, lost with a
// probability and delivered a number of actions late, as a robot's detector running beside the gait would.
#ifndef SNAKE_DDQN_RL_TASK_DETECTION_CHANNEL_H
#define SNAKE_DDQN_RL_TASK_DETECTION_CHANNEL_H

#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/rl/task/task_config.h"

namespace snake_ddqn
{
/// The generator stream of an episode seed that draws camera sensing's dropped detections (terrain: 1, layout:
/// 2, a map's jitter: 3).
constexpr std::uint64_t kDetectionDropStream = 4;

/// Delays and drops detections (CameraSensingConfig). One frame a reset and one an action go in (push); what
/// comes out is the goal's bearing of the frame `latency` pushes before, or nothing (not seen).
class DetectionChannel
{
public:
  /// Throws ConfigError for a config outside its table's ranges.
  explicit DetectionChannel(const CameraSensingConfig& config);
  /// An episode's start: forgets the detections in flight and seeds the drop draws from `episode_seed`'s
  /// stream kDetectionDropStream, so an episode repeats whatever came before it.
  void reset(std::uint64_t episode_seed);
  /// The detection of the frame just taken in; out the bearing [deg, positive left as beta, in [-180, 180]] of
  /// the one of `latency` frames before, or nullopt when that one did not see the goal (visible false or a
  /// bearing that is not finite), was dropped, or does not exist (fewer pushes since reset than latency + 1).
  /// Draws one uniform number per push whatever the detection, so drops do not depend on what was seen.
  std::optional<double> push(const GoalDetection& detection);

private:
  CameraSensingConfig config_;
  std::mt19937_64 drop_rng_;
  std::deque<std::optional<double>> in_flight_;  ///< bearings [deg] of the frames not yet delivered
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TASK_DETECTION_CHANNEL_H
