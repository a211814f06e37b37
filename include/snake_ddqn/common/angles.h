// Angle wraps and Euler angles, one place for the whole package.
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

/// ZYX Euler angles [rad] of a rotation: yaw about z, then pitch about the new y (positive turns x down towards
/// -z), then roll about the new x.
struct EulerZyx
{
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
};

/// The ZYX Euler angles of the unit quaternion (x, y, z, w); pitch clamped at +-90 deg.
inline EulerZyx eulerZyx(double x, double y, double z, double w)
{
  EulerZyx e;
  e.roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sin_pitch = 2.0 * (w * y - z * x);
  e.pitch = std::asin(sin_pitch < -1.0 ? -1.0 : (sin_pitch > 1.0 ? 1.0 : sin_pitch));
  e.yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return e;
}
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_ANGLES_H
