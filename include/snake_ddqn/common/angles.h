// Angle wraps, one place for the whole package.
#ifndef SNAKE_DDQN_COMMON_ANGLES_H
#define SNAKE_DDQN_COMMON_ANGLES_H

#include <cmath>

namespace snake_ddqn
{
/// Radians in one degree.
constexpr double kRadiansPerDegree = M_PI / 180.0;

/// Wraps an angle [deg] into [-180, 180]; values already in that range (both ends included) are unchanged,
/// others map into [-180, 180). The paper's beta (Eq. 8) keeps +-180 as they are.
inline double wrapDegrees(double angle_deg)
{
  if (angle_deg >= -180.0 && angle_deg <= 180.0)
    return angle_deg;
  double wrapped = std::fmod(angle_deg + 180.0, 360.0);
  if (wrapped < 0.0)
    wrapped += 360.0;
  return wrapped - 180.0;
}

/// Wraps an angle [rad] into (-pi, pi].
inline double wrapRadians(double angle_rad)
{
  const double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_ANGLES_H
