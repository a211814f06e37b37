// The head poses a robot's pose source (motion capture, odometry) sent, kept by stamp, so that a decision
// reads the pose of the moment it belongs to, not the latest one to arrive: the head's yaw swings with the
// wave, and 100 ms of latency is a large part of a period.
#ifndef SNAKE_DDQN_RL_ROBOT_POSE_BUFFER_H
#define SNAKE_DDQN_RL_ROBOT_POSE_BUFFER_H

#include <deque>
#include <optional>

#include "snake_ddqn/rl/task/observation_builder.h"

namespace snake_ddqn
{
/// A head pose and the time it was measured [s] (the message's stamp).
struct StampedPose
{
  double stamp = 0.0;
  HeadPose pose;
};

/// Poses in stamp order over the last `horizon` seconds before the newest.
class PoseBuffer
{
public:
  /// Stamps closer than this [s] are the same moment (a pose is read exactly at its own stamp).
  static constexpr double kSameStamp = 1e-6;

  /// `horizon` [s] > 0: how far behind the newest pose the buffer keeps poses. Throws std::invalid_argument
  /// for a horizon that is not positive and finite.
  explicit PoseBuffer(double horizon);
  /// Adds a pose (in any order: late messages go to their place; one of a stamp already held replaces it).
  /// Returns false, keeping nothing, for a stamp or pose that is not finite, or one older than the horizon.
  bool add(const StampedPose& pose);
  /// The pose at `stamp` [s]: the one stamped there (within kSameStamp), else linear between the two poses
  /// around it (the yaw the shorter way round) when they are at most `max_gap` [s] apart; nothing when
  /// `stamp` is outside the poses held (not arrived yet, or forgotten) or in a gap longer than `max_gap`
  /// (a dropped stretch: the head swayed meanwhile).
  std::optional<HeadPose> at(double stamp, double max_gap) const;
  /// The newest pose's stamp [s]; nothing when empty.
  std::optional<double> newestStamp() const;
  std::size_t size() const { return poses_.size(); }
  void clear() { poses_.clear(); }

private:
  double horizon_;
  std::deque<StampedPose> poses_;
};

/// `from` + s * (the shorter signed turn from `from` to `to`) [rad], s in [0, 1]; in (-pi, pi].
double interpolateYaw(double from, double to, double s);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_ROBOT_POSE_BUFFER_H
