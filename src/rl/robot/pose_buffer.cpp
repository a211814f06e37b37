// Head poses by stamp.
#include "snake_ddqn/rl/robot/pose_buffer.h"

#include "snake_ddqn/common/angles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
double interpolateYaw(double from, double to, double s)
{
  return wrapRadians(from + s * wrapRadians(to - from));
}

PoseBuffer::PoseBuffer(double horizon) : horizon_(horizon)
{
  if (!(horizon > 0.0) || !std::isfinite(horizon))
    throw std::invalid_argument("PoseBuffer: horizon " + std::to_string(horizon) + " s, expected > 0 and finite");
}

bool PoseBuffer::add(const StampedPose& pose)
{
  if (!std::isfinite(pose.stamp) || !std::isfinite(pose.pose.x) || !std::isfinite(pose.pose.y) ||
      !std::isfinite(pose.pose.yaw))
    return false;
  if (!poses_.empty() && pose.stamp < poses_.back().stamp - horizon_)
    return false;
  auto place = std::lower_bound(poses_.begin(), poses_.end(), pose.stamp - kSameStamp,
                                [](const StampedPose& held, double stamp) { return held.stamp < stamp; });
  if (place != poses_.end() && std::abs(place->stamp - pose.stamp) <= kSameStamp)
    *place = pose;
  else
    poses_.insert(place, pose);
  while (poses_.front().stamp < poses_.back().stamp - horizon_)
    poses_.pop_front();
  return true;
}

std::optional<HeadPose> PoseBuffer::at(double stamp, double max_gap) const
{
  if (poses_.empty() || !std::isfinite(stamp))
    return std::nullopt;
  auto after = std::lower_bound(poses_.begin(), poses_.end(), stamp - kSameStamp,
                                [](const StampedPose& held, double s) { return held.stamp < s; });
  if (after == poses_.end())
    return std::nullopt;  // not arrived yet
  if (std::abs(after->stamp - stamp) <= kSameStamp)
    return after->pose;
  if (after == poses_.begin())
    return std::nullopt;  // before the oldest held
  const StampedPose& before = *(after - 1);
  const double gap = after->stamp - before.stamp;
  if (gap > max_gap)
    return std::nullopt;
  const double s = (stamp - before.stamp) / gap;
  HeadPose pose;
  pose.x = before.pose.x + s * (after->pose.x - before.pose.x);
  pose.y = before.pose.y + s * (after->pose.y - before.pose.y);
  pose.yaw = interpolateYaw(before.pose.yaw, after->pose.yaw, s);
  return pose;
}

std::optional<double> PoseBuffer::newestStamp() const
{
  if (poses_.empty())
    return std::nullopt;
  return poses_.back().stamp;
}

}  // namespace snake_ddqn
