// Obstacles on the terrain: boxes and cylinders standing on the ground, fixed or moving along a path at a set
// speed (kinematic: the snake cannot push them, they push the snake). Plain data, Bullet-free.
#ifndef SNAKE_DDQN_SIM_OBSTACLE_H
#define SNAKE_DDQN_SIM_OBSTACLE_H

#include <string>
#include <vector>

namespace snake_ddqn
{
enum class ObstacleShape : int
{
  BOX = 0,      ///< length x width x height, turned by yaw about the vertical
  CYLINDER = 1  ///< radius x height, axis vertical
};

enum class ObstacleMotion : int
{
  STATIC = 0,   ///< stays at (x, y)
  SEGMENT = 1,  ///< back and forth between (x, y) and (to_x, to_y) at `speed`, starting towards (to_x, to_y)
  CIRCLE = 2    ///< counter-clockwise around (centre_x, centre_y) at `speed`, starting at (x, y)
};

const char* obstacleShapeName(ObstacleShape shape);     ///< "box" | "cylinder"
const char* obstacleMotionName(ObstacleMotion motion);  ///< "static" | "segment" | "circle"

/// One obstacle. Its footprint is centred on its position; its bottom stands on the ground (z = 0).
struct Obstacle
{
  ObstacleShape shape = ObstacleShape::BOX;
  double x = 0.0;       ///< centre at time 0 [m]
  double y = 0.0;       ///< [m]
  double yaw = 0.0;     ///< BOX: heading of its length about the vertical [rad]; kept while it moves
  double length = 0.2;  ///< BOX: side along its heading [m]
  double width = 0.2;   ///< BOX: side across its heading [m]
  double radius = 0.1;  ///< CYLINDER [m]
  double height = 0.3;  ///< [m]
  ObstacleMotion motion = ObstacleMotion::STATIC;
  double to_x = 0.0;      ///< SEGMENT: the far end of its path [m]
  double to_y = 0.0;      ///< [m]
  double centre_x = 0.0;  ///< CIRCLE: the centre of its path [m]
  double centre_y = 0.0;  ///< [m]
  double speed = 0.0;     ///< along its path [m/s], >= 0
};

/// Position of an obstacle's centre on the ground.
struct PlanePoint
{
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
};

/// Where the head is: its position [m] and heading [rad] in the world (the arena's) frame; the task, the
/// robot controller, the map and the planner all take it in this form.
struct HeadPose
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// An obstacle's pose at one instant (for display and tests).
struct ObstaclePose
{
  double x = 0.0;    ///< centre [m]
  double y = 0.0;    ///< [m]
  double yaw = 0.0;  ///< [rad]
};

/// A range sensor on the head: a horizontal fan of `rays` rays over `field_of_view`, centred on the head's
/// heading, from its nose at half the link height. Ray i points at yaw + angle_min + i * increment, with
/// angle_min = -field_of_view / 2 and increment = field_of_view / (rays - 1) (sensor_msgs/LaserScan's order:
/// counter-clockwise, seen from above). The default: 121 rays of 3 degrees all around, like the beta bins.
struct RangeSensorConfig
{
  int rays = 121;                 ///< [1], >= 2
  double field_of_view = 360.0;   ///< [deg], in (0, 360]
  double range_max = 2.0;         ///< beyond this a ray sees nothing [m]
};

/// Where `obstacle`'s centre is at time `t` [s] after the episode's start (its path, at its speed).
PlanePoint obstaclePositionAt(const Obstacle& obstacle, double t);
/// Its velocity at time `t` [m/s] (zero at the turning points of a segment's path is not guaranteed: the
/// velocity of the leg it is on).
PlanePoint obstacleVelocityAt(const Obstacle& obstacle, double t);
/// The radius of the smallest circle about its centre that holds its footprint [m].
double obstacleBoundingRadius(const Obstacle& obstacle);

/// Throws ConfigError "<context>: key '<field>': value '<v>' is invalid: expected ..." for a size that is not
/// positive and finite, a negative or non-finite speed, or a non-finite position.
void validateObstacle(const Obstacle& obstacle, const std::string& context);

/// Throws ConfigError "<context>: key '<field>': value '<v>' is invalid: expected ..." for fewer than 2 rays,
/// a field of view outside (0, 360] or a range_max that is not positive and finite.
void validateRangeSensor(const RangeSensorConfig& sensor, const std::string& context);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_OBSTACLE_H
