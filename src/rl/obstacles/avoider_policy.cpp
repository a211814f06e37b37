#include "snake_ddqn/rl/obstacles/avoider_policy.h"

#include <cmath>
#include <limits>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
ReactiveAvoiderPolicy::ReactiveAvoiderPolicy(double threshold_deg, double clearance, double half_width_deg)
  : steer_(threshold_deg), clearance_(clearance), half_width_deg_(half_width_deg)
{
  if (!(clearance > 0.0) || !std::isfinite(clearance))
    throw ConfigError("avoider policy: clearance " + std::to_string(clearance) +
                      " [m] is invalid: expected a positive distance");
  if (!(half_width_deg >= 0.0 && half_width_deg < 180.0))
    throw ConfigError("avoider policy: half width " + std::to_string(half_width_deg) +
                      " [deg] is invalid: expected an angle in [0, 180)");
}

double ReactiveAvoiderPolicy::targetBearing(double beta_deg, const RangeReading& reading, double goal_distance) const
{
  const RangeSensorConfig& sensor = reading.sensor;
  const int rays = static_cast<int>(reading.ranges.size());
  const double increment = sensor.field_of_view / (sensor.rays - 1);
  const double room = std::min(clearance_, goal_distance);
  auto bearing = [&](int i) { return wrapDegrees(-sensor.field_of_view / 2 + i * increment); };
  double best = std::numeric_limits<double>::quiet_NaN();
  double best_off = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rays; ++i)
  {
    const double b = bearing(i);
    bool free = true;
    for (int j = 0; free && j < rays; ++j)
      if (std::abs(wrapDegrees(bearing(j) - b)) <= half_width_deg_)
        free = reading.ranges[static_cast<std::size_t>(j)] >= room;
    const double off = std::abs(wrapDegrees(b - beta_deg));
    if (free && off < best_off)
    {
      best_off = off;
      best = b;
    }
  }
  return best;
}

int ReactiveAvoiderPolicy::selectAction(const Observation& observation, const EnvironmentInfo& info)
{
  if (!info.ranges || !info.beta_deg || !info.goal_distance)
    return steer_.selectAction(observation, info);
  const RangeReading& reading = *info.ranges;
  const double target = targetBearing(*info.beta_deg, reading, *info.goal_distance);
  if (std::isnan(target))
  {
    // Boxed in: turn to the side that sees farther.
    const double increment = reading.sensor.field_of_view / (reading.sensor.rays - 1);
    double left = 0.0, right = 0.0;
    for (std::size_t i = 0; i < reading.ranges.size(); ++i)
    {
      const double b = wrapDegrees(-reading.sensor.field_of_view / 2 + static_cast<double>(i) * increment);
      const double r = std::min(reading.ranges[i], reading.sensor.range_max);
      (b > 0.0 ? left : right) += b == 0.0 ? 0.0 : r;
    }
    return static_cast<int>(left >= right ? Gait::LEFT_SERPENTINE : Gait::RIGHT_SERPENTINE);
  }
  EnvironmentInfo steered = info;
  steered.beta_deg = target;
  return steer_.selectAction(observation, steered);
}

}  // namespace snake_ddqn
