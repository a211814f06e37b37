// Obstacles for tests: a static box or cylinder 0.3 m high, the rest of Obstacle's fields at their defaults.
#ifndef SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H
#define SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H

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
}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_OBSTACLE_TEST_UTIL_H
