#include "snake_ddqn/sim/obstacle.h"

#include <cmath>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
struct PathState
{
  PlanePoint position;
  PlanePoint velocity;
};

PathState segmentAt(const Obstacle& o, double t)
{
  const double dx = o.to_x - o.x, dy = o.to_y - o.y;
  const double length = std::hypot(dx, dy);
  if (length <= 0.0 || o.speed <= 0.0)
    return { { o.x, o.y }, { 0.0, 0.0 } };
  // Distance travelled, folded onto one round trip of 2 * length.
  const double s = std::fmod(o.speed * std::max(t, 0.0), 2.0 * length);
  const double ux = dx / length, uy = dy / length;
  if (s <= length)
    return { { o.x + ux * s, o.y + uy * s }, { ux * o.speed, uy * o.speed } };
  const double back = s - length;
  return { { o.to_x - ux * back, o.to_y - uy * back }, { -ux * o.speed, -uy * o.speed } };
}

PathState circleAt(const Obstacle& o, double t)
{
  const double r = std::hypot(o.x - o.centre_x, o.y - o.centre_y);
  if (r <= 0.0 || o.speed <= 0.0)
    return { { o.x, o.y }, { 0.0, 0.0 } };
  const double angle = std::atan2(o.y - o.centre_y, o.x - o.centre_x) + o.speed / r * std::max(t, 0.0);
  return { { o.centre_x + r * std::cos(angle), o.centre_y + r * std::sin(angle) },
           { -o.speed * std::sin(angle), o.speed * std::cos(angle) } };
}

PathState pathAt(const Obstacle& o, double t)
{
  switch (o.motion)
  {
    case ObstacleMotion::SEGMENT:
      return segmentAt(o, t);
    case ObstacleMotion::CIRCLE:
      return circleAt(o, t);
    case ObstacleMotion::STATIC:
      break;
  }
  return { { o.x, o.y }, { 0.0, 0.0 } };
}

[[noreturn]] void fail(const std::string& context, const char* key, double value, const std::string& expected)
{
  throw ConfigError(context + ": key '" + key + "': value '" + doubleToYamlText(value) +
                    "' is invalid: expected " + expected);
}
}  // namespace

const char* obstacleShapeName(ObstacleShape shape)
{
  return shape == ObstacleShape::CYLINDER ? "cylinder" : "box";
}

const char* obstacleMotionName(ObstacleMotion motion)
{
  switch (motion)
  {
    case ObstacleMotion::SEGMENT:
      return "segment";
    case ObstacleMotion::CIRCLE:
      return "circle";
    case ObstacleMotion::STATIC:
      break;
  }
  return "static";
}

PlanePoint obstaclePositionAt(const Obstacle& obstacle, double t)
{
  return pathAt(obstacle, t).position;
}

PlanePoint obstacleVelocityAt(const Obstacle& obstacle, double t)
{
  return pathAt(obstacle, t).velocity;
}

double obstacleBoundingRadius(const Obstacle& obstacle)
{
  if (obstacle.shape == ObstacleShape::CYLINDER)
    return obstacle.radius;
  return 0.5 * std::hypot(obstacle.length, obstacle.width);
}

void validateObstacle(const Obstacle& o, const std::string& context)
{
  const std::string positive = "a positive finite size [m]";
  if (o.shape == ObstacleShape::BOX)
  {
    if (!(o.length > 0.0) || !std::isfinite(o.length))
      fail(context, "length", o.length, positive);
    if (!(o.width > 0.0) || !std::isfinite(o.width))
      fail(context, "width", o.width, positive);
    if (!std::isfinite(o.yaw))
      fail(context, "yaw", o.yaw, "a finite angle [rad]");
  }
  else if (!(o.radius > 0.0) || !std::isfinite(o.radius))
    fail(context, "radius", o.radius, positive);
  if (!(o.height > 0.0) || !std::isfinite(o.height))
    fail(context, "height", o.height, positive);
  const std::pair<const char*, double> coordinates[] = { { "x", o.x },   { "y", o.y },
                                                         { "to_x", o.to_x }, { "to_y", o.to_y },
                                                         { "centre_x", o.centre_x }, { "centre_y", o.centre_y } };
  for (const auto& [key, value] : coordinates)
    if (!std::isfinite(value))
      fail(context, key, value, "a finite coordinate [m]");
  if (!(o.speed >= 0.0) || !std::isfinite(o.speed))
    fail(context, "speed", o.speed, "a finite speed >= 0 [m/s]");
}

void validateRangeSensor(const RangeSensorConfig& sensor, const std::string& context)
{
  if (sensor.rays < 2)
    fail(context, "rays", sensor.rays, "an integer >= 2");
  if (!(sensor.field_of_view > 0.0 && sensor.field_of_view <= 360.0))
    fail(context, "field_of_view", sensor.field_of_view, "an angle in (0, 360] [deg]");
  if (!(sensor.range_max > 0.0) || !std::isfinite(sensor.range_max))
    fail(context, "range_max", sensor.range_max, "a positive finite distance [m]");
}

}  // namespace snake_ddqn
