#include "obstacle_bodies.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bullet.h"

namespace snake_ddqn
{
namespace
{

btTransform poseAt(const Obstacle& o, double t)
{
  const PlanePoint p = obstaclePositionAt(o, t);
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(static_cast<btScalar>(p.x), static_cast<btScalar>(p.y), static_cast<btScalar>(o.height / 2)));
  pose.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(o.yaw)));
  return pose;
}

std::unique_ptr<btCollisionShape> shapeOf(const Obstacle& o)
{
  const btScalar half_height = static_cast<btScalar>(o.height / 2);
  std::unique_ptr<btCollisionShape> shape;
  if (o.shape == ObstacleShape::CYLINDER)
    shape = std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(o.radius), static_cast<btScalar>(o.radius), half_height));
  else
    shape = std::make_unique<btBoxShape>(
        btVector3(static_cast<btScalar>(o.length / 2), static_cast<btScalar>(o.width / 2), half_height));
  // A thin margin: rays and contacts then see the obstacle within ~1 mm of its true surface.
  shape->setMargin(static_cast<btScalar>(0.001));
  return shape;
}
}  // namespace

struct ObstacleBodies::Body
{
  Obstacle obstacle;
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
};

ObstacleBodies::ObstacleBodies(btDiscreteDynamicsWorld& world, const std::vector<Obstacle>& obstacles, double friction)
  : world_(world)
{
  for (const Obstacle& o : obstacles)
  {
    auto b = std::make_unique<Body>();
    b->obstacle = o;
    b->shape = shapeOf(o);
    b->motion = std::make_unique<btDefaultMotionState>(poseAt(o, 0.0));
    btRigidBody::btRigidBodyConstructionInfo info(0, b->motion.get(), b->shape.get());
    info.m_friction = static_cast<btScalar>(friction);
    info.m_restitution = 0;
    b->body = std::make_unique<btRigidBody>(info);
    if (o.motion != ObstacleMotion::STATIC)
    {
      // Kinematic: Bullet reads its pose from the motion state before each step and gives contacts the
      // velocity of that move; its infinite mass is never pushed back.
      b->body->setCollisionFlags(b->body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      b->body->setActivationState(DISABLE_DEACTIVATION);
    }
    world_.addRigidBody(b->body.get(), kObstacleGroup, kSnakeGroup);
    bodies_.push_back(std::move(b));
  }
}

ObstacleBodies::~ObstacleBodies()
{
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it)
    world_.removeRigidBody((*it)->body.get());
}

void ObstacleBodies::moveTo(double t)
{
  for (const auto& b : bodies_)
    if (b->obstacle.motion != ObstacleMotion::STATIC)
      b->motion->setWorldTransform(poseAt(b->obstacle, t));
}

bool ObstacleBodies::owns(const btCollisionObject* object) const
{
  for (const auto& b : bodies_)
    if (b->body.get() == object)
      return true;
  return false;
}

int ObstacleBodies::linksTouching(btDispatcher& dispatcher, const std::vector<const btCollisionObject*>& links,
                                  double distance) const
{
  std::vector<bool> touching(links.size(), false);
  const int manifolds = dispatcher.getNumManifolds();
  for (int i = 0; i < manifolds; ++i)
  {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const btCollisionObject* link = owns(a) ? b : (owns(b) ? a : nullptr);
    if (!link)
      continue;
    for (std::size_t k = 0; k < links.size(); ++k)
      if (links[k] == link)
        for (int c = 0; c < manifold->getNumContacts(); ++c)
          if (manifold->getContactPoint(c).getDistance() <= distance)
            touching[k] = true;
  }
  return static_cast<int>(std::count(touching.begin(), touching.end(), true));
}

std::vector<double> ObstacleBodies::castRays(const RangeSensorConfig& sensor, double x, double y, double z,
                                             double yaw) const
{
  std::vector<double> ranges(static_cast<std::size_t>(sensor.rays), std::numeric_limits<double>::infinity());
  const double fov = sensor.field_of_view * M_PI / 180.0;
  const double increment = fov / (sensor.rays - 1);
  const btVector3 from(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z));
  for (int i = 0; i < sensor.rays; ++i)
  {
    const double angle = yaw - fov / 2 + i * increment;
    const btVector3 to = from + btVector3(static_cast<btScalar>(std::cos(angle)), static_cast<btScalar>(std::sin(angle)), 0) *
                                    static_cast<btScalar>(sensor.range_max);
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    // As the snake sees them (obstacles collide with the snake group), and nothing but obstacles.
    hit.m_collisionFilterGroup = kSnakeGroup;
    hit.m_collisionFilterMask = kObstacleGroup;
    // Bullet's default convex ray test (sub-simplex) stops up to 7 mm short of a cylinder or an oblique face;
    // the GJK cast is within 1 mm.
    hit.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    world_.rayTest(from, to, hit);
    if (hit.hasHit())
      ranges[static_cast<std::size_t>(i)] = hit.m_closestHitFraction * sensor.range_max;
  }
  return ranges;
}

void ObstacleBodies::addToScene(CameraScene& scene, const Colour& static_colour, const Colour& moving_colour) const
{
  for (std::size_t i = 0; i < bodies_.size(); ++i)
  {
    const Obstacle& o = bodies_[i]->obstacle;
    btTransform pose;
    bodies_[i]->motion->getWorldTransform(pose);
    const btVector3& p = pose.getOrigin();
    const Vec3 centre{ p.x(), p.y(), p.z() };
    const Material material{ static_cast<std::uint16_t>(kLabelFirstObstacle + i),
                             o.motion == ObstacleMotion::STATIC ? static_colour : moving_colour };
    if (o.shape == ObstacleShape::CYLINDER)
    {
      scene.cylinders.push_back(SceneCylinder{ centre, o.radius, o.height / 2, material });
      continue;
    }
    const btMatrix3x3& r = pose.getBasis();  // columns: the box's axes in the world
    std::array<Vec3, 3> rotation;
    for (int k = 0; k < 3; ++k)
      rotation[static_cast<std::size_t>(k)] = Vec3{ r[0][k], r[1][k], r[2][k] };
    scene.boxes.push_back(SceneBox{ centre, rotation, Vec3{ o.length / 2, o.width / 2, o.height / 2 }, material });
  }
}

std::vector<ObstaclePose> ObstacleBodies::poses() const
{
  std::vector<ObstaclePose> out;
  out.reserve(bodies_.size());
  for (const auto& b : bodies_)
  {
    btTransform pose;
    b->motion->getWorldTransform(pose);
    const btMatrix3x3& r = pose.getBasis();
    out.push_back({ pose.getOrigin().x(), pose.getOrigin().y(), std::atan2(r[1][0], r[0][0]) });
  }
  return out;
}

}  // namespace snake_ddqn
