// The obstacles of a SnakeWorld as Bullet bodies: static ones fixed, moving ones kinematic (driven along their
// paths, so contacts see their velocity and they push the snake without being pushed). Private to src/sim.
#ifndef SNAKE_DDQN_SIM_OBSTACLE_BODIES_H
#define SNAKE_DDQN_SIM_OBSTACLE_BODIES_H

#include <memory>
#include <vector>

#include "snake_ddqn/sim/obstacle.h"
#include "camera_renderer.h"
#include "snake_ddqn/sim/snake_world.h"

class btCollisionObject;
class btCollisionShape;
class btDefaultMotionState;
class btDiscreteDynamicsWorld;
class btDispatcher;
class btRigidBody;

namespace snake_ddqn
{
/// Collision groups of a SnakeWorld: the ground and the obstacles collide with the snake only; rays see the
/// obstacles only.
constexpr int kGroundGroup = 1;
constexpr int kSnakeGroup = 2;
constexpr int kObstacleGroup = 4;

class ObstacleBodies
{
public:
  /// Adds `obstacles` to `world` (which must outlive this object) at their time-0 poses, with Coulomb
  /// friction `friction` [1] against the links.
  ObstacleBodies(btDiscreteDynamicsWorld& world, const std::vector<Obstacle>& obstacles, double friction);
  ~ObstacleBodies();  ///< removes them from the world
  ObstacleBodies(const ObstacleBodies&) = delete;
  ObstacleBodies& operator=(const ObstacleBodies&) = delete;

  /// Moves the kinematic obstacles to their poses at time `t` [s]; call before the step that ends at `t`
  /// (Bullet derives their velocity from the previous pose).
  void moveTo(double t);
  /// How many of `links` have a contact point with an obstacle no farther than `distance` [m] in the
  /// dispatcher's manifolds (those of the last step).
  int linksTouching(btDispatcher& dispatcher, const std::vector<const btCollisionObject*>& links,
                    double distance) const;
  /// Casts the fan of `sensor` (validateRangeSensor first) from (x, y, z) [m] with heading `yaw` [rad] against the obstacles only:
  /// the distance to the first obstacle per ray [m], +infinity when none is within range_max.
  std::vector<double> castRays(const RangeSensorConfig& sensor, double x, double y, double z, double yaw) const;
  /// Adds every obstacle at its pose now to `scene`, obstacle i labelled kLabelFirstObstacle + i, static ones
  /// coloured `static_colour`, moving ones `moving_colour`.
  void addToScene(CameraScene& scene, const Colour& static_colour, const Colour& moving_colour) const;
  /// Every obstacle's pose now: centre and heading.
  std::vector<ObstaclePose> poses() const;

private:
  struct Body;
  bool owns(const btCollisionObject* object) const;
  btDiscreteDynamicsWorld& world_;
  std::vector<std::unique_ptr<Body>> bodies_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_OBSTACLE_BODIES_H
