// Obstacles for tests: a static box or cylinder 0.3 m high, the rest of Obstacle's fields at their defaults, and
// the comparison of two obstacle lists field by field.
#ifndef SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H
#define SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H

#include <cstddef>
#include <vector>

#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
namespace test
{
/// A box centred at (x, y) [m], `length` along its heading `yaw` [rad], `width` across [m].
inline Obstacle box(double x, double y, double length, double width, double yaw = 0.0)
{
  Obstacle o;
  o.shape = ObstacleShape::BOX;
  o.x = x;
  o.y = y;
  o.yaw = yaw;
  o.length = length;
  o.width = width;
  return o;
}

/// A cylinder of `radius` [m] centred at (x, y) [m].
inline Obstacle cylinder(double x, double y, double radius)
{
  Obstacle o;
  o.shape = ObstacleShape::CYLINDER;
  o.x = x;
  o.y = y;
  o.radius = radius;
  return o;
}

/// Every field equal, exactly (draws are deterministic).
inline bool sameObstacle(const Obstacle& a, const Obstacle& b)
{
  return a.shape == b.shape && a.x == b.x && a.y == b.y && a.yaw == b.yaw && a.length == b.length &&
         a.width == b.width && a.radius == b.radius && a.height == b.height && a.motion == b.motion &&
         a.to_x == b.to_x && a.to_y == b.to_y && a.centre_x == b.centre_x && a.centre_y == b.centre_y &&
         a.speed == b.speed;
}

/// The same obstacles in the same order.
inline bool sameLayout(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameObstacle(a[i], b[i]))
      return false;
  return true;
}
}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H
