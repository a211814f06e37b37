// The Bullet physics world of one snake robot on one terrain (btMultiBody, Featherstone).
#include "snake_ddqn/sim/snake_world.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "snake_world_impl.h"

namespace snake_ddqn
{
namespace
{

// Collision groups (obstacle_bodies.h): the ground and the obstacles collide with the snake, the snake's
// links not with each other (self collision is off in the multibody as well; adjacent links touch at their
// joints by construction).

// Coulomb friction of an obstacle's surface against a link [1] (times the link's anisotropy): a painted
// wall or post.
constexpr double kObstacleFriction = 0.5;
// A link within this of an obstacle touches it [m] (Bullet keeps contact points up to a few cm apart).
constexpr double kContactDistance = 0.001;

// Hard joint stops at +-joint_limit besides the clamped servo targets: two more solver rows per joint,
// about 10% of the step time, and not needed by the gaits (|command| <= joint_limit, and the servos
// track within ~0.07 rad rms). Off.
constexpr bool kJointLimitConstraints = false;
constexpr bool kMultipointPlaneContacts = false;

bool finite(const btVector3& v)
{
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

void require(bool ok, const std::string& what)
{
  if (!ok)
    throw ConfigError("SnakeWorld: " + what);
}
}  // namespace

void SnakeWorld::Impl::teardown()
{
  obstacle_bodies.reset();
  if (world)
  {
    for (auto it = limits.rbegin(); it != limits.rend(); ++it)
      world->removeMultiBodyConstraint(it->get());
    for (auto it = motors.rbegin(); it != motors.rend(); ++it)
      world->removeMultiBodyConstraint(it->get());
    for (auto it = colliders.rbegin(); it != colliders.rend(); ++it)
      world->removeCollisionObject(it->get());
    if (body)
      world->removeMultiBody(body.get());
    if (ground)
      world->removeRigidBody(ground.get());
  }
  limits.clear();
  motors.clear();
  colliders.clear();
  body.reset();
  link_shape.reset();
  ground.reset();
  ground_shape.reset();
  world.reset();
  solver.reset();
  broadphase.reset();
  dispatcher.reset();
  collision_configuration.reset();
}

void SnakeWorld::Impl::build(double x, double y, double yaw)
{
  const PhysicsConfig& physics = snake.physics;
  const SnakeBodyConfig& cfg = snake.body;
  const double dt = physics.time_step;

  // The whole world is rebuilt on every reset: no contact cache, warm-start impulse or broadphase pair
  // survives from the previous episode, so a reset world is bit-identical to a new one.
  collision_configuration = std::make_unique<btDefaultCollisionConfiguration>();
  // Box-plane contacts: Bullet adds one new point per box and step and keeps up to 4 in the manifold
  // (about 1.5 per link while crawling). setPlaneConvexMultipointIterations() would give all 4 at once,
  // but it measured 1.4x slower overall for the same gait speeds and turning rates.
  if (kMultipointPlaneContacts)
    collision_configuration->setPlaneConvexMultipointIterations(3, 3);
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_configuration.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<PhasedWorld>(dispatcher.get(), broadphase.get(), solver.get(), collision_configuration.get());
  if (physics.momentum_correction)
    world->hook = [this](PhasedWorld::Phase phase) {
      (phase == PhasedWorld::AFTER_UNCONSTRAINED_UPDATE ? after_unconstrained : before_positions) = momenta();
    };
  world->setGravity(btVector3(0, 0, static_cast<btScalar>(-physics.gravity)));
  btContactSolverInfo& info = world->getSolverInfo();
  info.m_numIterations = physics.solver_iterations;
  // Two friction directions per contact; the multibody solver then applies the anisotropic friction of
  // the link colliders to both (physics-probe notes), which models the belly scales / passive wheels.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  // Ground: a static plane z = 0 carrying the terrain's contact parameters. Bullet combines friction and
  // restitution as products and rolling/spinning friction as r_ground * f_link + r_link * f_ground, so
  // with link friction 1, link restitution 1 and link rolling/spinning 0 the terrain values apply as is.
  ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  {
    btRigidBody::btRigidBodyConstructionInfo ground_info(0, nullptr, ground_shape.get());
    ground = std::make_unique<btRigidBody>(ground_info);
  }
  ground->setFriction(static_cast<btScalar>(terrain.friction));
  ground->setRestitution(static_cast<btScalar>(terrain.restitution));
  ground->setRollingFriction(static_cast<btScalar>(terrain.rolling_friction));
  ground->setSpinningFriction(static_cast<btScalar>(terrain.spinning_friction));
  if (terrain.contact_stiffness > 0.0)
    ground->setContactStiffnessAndDamping(static_cast<btScalar>(terrain.contact_stiffness),
                                          static_cast<btScalar>(terrain.contact_damping));
  world->addRigidBody(ground.get(), kGroundGroup, kSnakeGroup);

  // The snake: body links b = 0 (head) .. n-1 (tail) along the head's -x axis; joint j joins body links
  // j and j+1. The multibody's base is the middle link and the others hang off it in two chains (Bullet
  // needs parents before children: first the head side outwards, then the tail side). With the head as
  // the base, Bullet's first-order position update (base moved along its velocity, joints along theirs)
  // let the undulating snake creep ~2.5 cm/s without any friction (momentum drift, O(dt)); with the
  // middle link as the base the drift is ~0.2 cm/s. The head is still what headX/headY/headYaw read.
  const int link_count = cfg.link_count;
  const int joint_count = link_count - 1;
  base_body = (link_count - 1) / 2;
  const btVector3 half_extents(static_cast<btScalar>(cfg.link_length / 2), static_cast<btScalar>(cfg.link_width / 2),
                               static_cast<btScalar>(cfg.link_height / 2));
  link_shape = std::make_unique<btBoxShape>(half_extents);
  link_shape->setMargin(static_cast<btScalar>(0.1 * std::min({cfg.link_length, cfg.link_width, cfg.link_height}) / 2));
  btVector3 inertia(0, 0, 0);
  link_shape->calculateLocalInertia(static_cast<btScalar>(cfg.link_mass), inertia);

  body = std::make_unique<btMultiBody>(joint_count, static_cast<btScalar>(cfg.link_mass), inertia, false, false);
  mb_of_body.assign(static_cast<std::size_t>(link_count), -1);
  mb_of_joint.assign(static_cast<std::size_t>(joint_count), -1);
  const btScalar half = static_cast<btScalar>(cfg.link_length / 2);
  int next = 0;
  auto addLink = [&](int b, int parent_body, int joint) {
    const bool is_pitch = ((joint % 2) == 0) == cfg.first_joint_is_pitch;
    // Positive joint angle = the head-side link rotated positively about the tail-side link's y axis
    // (pitch: head side nose-down) or z axis (yaw: head side counter-clockwise seen from above). The axis
    // is given in the child's frame: + when the child is the head-side link, - when it is the tail side.
    const bool child_is_head_side = b < parent_body;
    const btScalar sign = child_is_head_side ? 1 : -1;
    const btVector3 axis = is_pitch ? btVector3(0, sign, 0) : btVector3(0, 0, sign);
    const btVector3 offset(child_is_head_side ? half : -half, 0, 0);  // parent COM -> pivot -> child COM
    const int parent = parent_body == base_body ? -1 : mb_of_body[static_cast<std::size_t>(parent_body)];
    body->setupRevolute(next, static_cast<btScalar>(cfg.link_mass), inertia, parent, btQuaternion::getIdentity(),
                        axis, offset, offset, true);
    mb_of_body[static_cast<std::size_t>(b)] = next;
    mb_of_joint[static_cast<std::size_t>(joint)] = next;
    ++next;
  };
  for (int b = base_body - 1; b >= 0; --b)
    addLink(b, b + 1, b);
  for (int b = base_body + 1; b < link_count; ++b)
    addLink(b, b - 1, b - 1);
  body->setHasSelfCollision(false);
  body->setLinearDamping(static_cast<btScalar>(terrain.linear_damping));
  body->setAngularDamping(static_cast<btScalar>(terrain.angular_damping));
  body->setCanSleep(false);
  body->finalizeMultiDof();

  const btVector3 forward(static_cast<btScalar>(std::cos(yaw)), static_cast<btScalar>(std::sin(yaw)), 0);
  btTransform base_pose;
  base_pose.setIdentity();
  base_pose.setOrigin(btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y),
                                static_cast<btScalar>(cfg.link_height / 2)) -
                      forward * static_cast<btScalar>(base_body * cfg.link_length));
  base_pose.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)));
  body->setBaseWorldTransform(base_pose);
  for (int i = 0; i < joint_count; ++i)
  {
    body->setJointPos(i, 0);
    body->setJointVel(i, 0);
  }
  body->setBaseVel(btVector3(0, 0, 0));
  body->setBaseOmega(btVector3(0, 0, 0));
  world->addMultiBody(body.get(), kSnakeGroup, kGroundGroup | kObstacleGroup);

  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body->forwardKinematics(world_to_local, local_origin);

  for (int b = 0; b < link_count; ++b)  // colliders in body order: [0] = head
  {
    const int link = b == base_body ? -1 : mb_of_body[static_cast<std::size_t>(b)];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    collider->setCollisionShape(link_shape.get());
    collider->setFriction(1);
    collider->setRestitution(1);
    collider->setRollingFriction(0);
    collider->setSpinningFriction(0);
    // Local x is along the body. Passive wheels / scales: low friction in the body's x-z plane (the wheels'
    // rolling plane), high along the wheel axis y.
    collider->setAnisotropicFriction(btVector3(static_cast<btScalar>(terrain.anisotropy_along),
                                               static_cast<btScalar>(terrain.anisotropy_side),
                                               static_cast<btScalar>(terrain.anisotropy_along)),
                                     btCollisionObject::CF_ANISOTROPIC_FRICTION);
    collider->setActivationState(DISABLE_DEACTIVATION);
    world->addCollisionObject(collider.get(), kSnakeGroup, kGroundGroup | kObstacleGroup);
    if (link < 0)
      body->setBaseCollider(collider.get());
    else
      body->getLink(link).m_collider = collider.get();
    colliders.push_back(std::move(collider));
  }
  body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);

  // Position servos with a torque limit: one impulse-limited velocity row per joint.
  const btScalar max_impulse = static_cast<btScalar>(cfg.motor_torque_limit * dt);
  for (int i = 0; i < joint_count; ++i)
  {
    auto motor = std::make_unique<btMultiBodyJointMotor>(body.get(), mb_of_joint[static_cast<std::size_t>(i)], 0,
                                                         max_impulse);
    motor->setPositionTarget(0, static_cast<btScalar>(cfg.motor_position_gain));
    motor->setVelocityTarget(0, static_cast<btScalar>(cfg.motor_velocity_gain));
    motor->setRhsClamp(static_cast<btScalar>(cfg.motor_max_velocity));
    world->addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
  }
  if (kJointLimitConstraints)
  {
    for (int i = 0; i < joint_count; ++i)
    {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(
          body.get(), mb_of_joint[static_cast<std::size_t>(i)], static_cast<btScalar>(-cfg.joint_limit),
          static_cast<btScalar>(cfg.joint_limit));
      world->addMultiBodyConstraint(limit.get());
      limits.push_back(std::move(limit));
    }
  }

  if (!obstacle_list.empty())
    obstacle_bodies = std::make_unique<ObstacleBodies>(*world, obstacle_list, kObstacleFriction);

  steps = 0;
  blown_up = false;
  previous_positions.clear();
  for (const auto& collider : colliders)
    previous_positions.push_back(collider->getWorldTransform().getOrigin());
}

void SnakeWorld::Impl::checkHealth()
{
  const double dt = snake.physics.time_step;
  const double max_step = snake.physics.max_link_speed * dt;
  bool ok = finite(body->getBaseOmega()) && finite(body->getBaseVel());
  for (std::size_t i = 0; i < colliders.size(); ++i)
  {
    const btTransform& tr = colliders[i]->getWorldTransform();
    const btVector3& p = tr.getOrigin();
    const btQuaternion q = tr.getRotation();
    if (!finite(p) || !std::isfinite(q.w()) || !finite(btVector3(q.x(), q.y(), q.z())))
    {
      ok = false;
      break;
    }
    // Link speed from its displacement over the step [m/s].
    if ((p - previous_positions[i]).length() > max_step)
      ok = false;
    previous_positions[i] = p;
  }
  for (int i = 0; ok && i < body->getNumLinks(); ++i)
    ok = std::isfinite(body->getJointPos(i)) && std::isfinite(body->getJointVel(i));
  if (!ok)
    blown_up = true;
}

SnakeWorld::SnakeWorld(const SnakeConfig& snake, const TerrainConfig& terrain)
  : impl_(std::make_unique<Impl>(snake, terrain))
{
  const PhysicsConfig& p = snake.physics;
  const SnakeBodyConfig& b = snake.body;
  require(b.link_count >= 2, "body.link_count must be >= 2, got " + std::to_string(b.link_count));
  require(p.time_step > 0.0 && std::isfinite(p.time_step), "physics.time_step must be > 0");
  require(p.solver_iterations >= 1, "physics.solver_iterations must be >= 1");
  require(b.link_length > 0.0 && b.link_width > 0.0 && b.link_height > 0.0, "link dimensions must be > 0");
  require(b.link_mass > 0.0, "body.link_mass must be > 0");
  require(b.joint_limit > 0.0, "body.joint_limit must be > 0");
  require(b.motor_torque_limit >= 0.0, "body.motor_torque_limit must be >= 0");
  require(terrain.friction >= 0.0, "terrain friction must be >= 0");
  impl_->build(0.0, 0.0, 0.0);
}

SnakeWorld::~SnakeWorld() = default;

void SnakeWorld::reset(double x, double y, double yaw)
{
  impl_->teardown();
  impl_->build(x, y, yaw);
}

void SnakeWorld::setTerrain(const TerrainConfig& terrain)
{
  validateTerrain(terrain, "SnakeWorld::setTerrain: terrain '" + terrain.name + "'");
  impl_->terrain = terrain;
}

void SnakeWorld::setObstacles(const std::vector<Obstacle>& obstacles)
{
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    validateObstacle(obstacles[i], "SnakeWorld::setObstacles: obstacle " + std::to_string(i));
  Impl& m = *impl_;
  m.obstacle_bodies.reset();
  m.obstacle_list = obstacles;
  if (!obstacles.empty())
  {
    m.obstacle_bodies = std::make_unique<ObstacleBodies>(*m.world, obstacles, kObstacleFriction);
    m.obstacle_bodies->moveTo(time());
  }
}

const std::vector<Obstacle>& SnakeWorld::obstacles() const
{
  return impl_->obstacle_list;
}

std::vector<ObstaclePose> SnakeWorld::obstaclePoses() const
{
  return impl_->obstacle_bodies ? impl_->obstacle_bodies->poses() : std::vector<ObstaclePose>();
}

int SnakeWorld::obstacleContactLinks() const
{
  const Impl& m = *impl_;
  if (!m.obstacle_bodies)
    return 0;
  std::vector<const btCollisionObject*> links;
  for (const auto& collider : m.colliders)
    links.push_back(collider.get());
  return m.obstacle_bodies->linksTouching(*m.dispatcher, links, kContactDistance);
}

std::vector<double> SnakeWorld::rangeScan(const RangeSensorConfig& sensor) const
{
  const Impl& m = *impl_;
  const btTransform& head = m.colliders.front()->getWorldTransform();
  const double yaw = headYaw();
  const double reach = m.snake.body.rangeSensorOffset();
  const double x = head.getOrigin().x() + reach * std::cos(yaw);
  const double y = head.getOrigin().y() + reach * std::sin(yaw);
  const double z = m.snake.body.link_height / 2;
  validateRangeSensor(sensor, "SnakeWorld::rangeScan");
  if (!m.obstacle_bodies)
    return std::vector<double>(static_cast<std::size_t>(sensor.rays), std::numeric_limits<double>::infinity());
  return m.obstacle_bodies->castRays(sensor, x, y, z, yaw);
}

void SnakeWorld::setJointTargets(const std::vector<double>& angles)
{
  static const std::vector<double> kNoVelocities;
  setJointTargets(angles, kNoVelocities);
}

void SnakeWorld::setJointTargets(const std::vector<double>& angles, const std::vector<double>& velocities)
{
  Impl& m = *impl_;
  const std::size_t n = m.motors.size();
  if (angles.size() != n || (!velocities.empty() && velocities.size() != n))
    throw std::invalid_argument("SnakeWorld::setJointTargets: expected " + std::to_string(n) + " joints, got " +
                                std::to_string(angles.size()) + " angles and " + std::to_string(velocities.size()) +
                                " velocities");
  const double limit = m.snake.body.joint_limit;
  const btScalar kp = static_cast<btScalar>(m.snake.body.motor_position_gain);
  const btScalar kd = static_cast<btScalar>(m.snake.body.motor_velocity_gain);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(angles[i]) || (!velocities.empty() && !std::isfinite(velocities[i])))
      throw std::invalid_argument("SnakeWorld::setJointTargets: joint " + std::to_string(i) +
                                  ": target is not a finite number");
    const double q = std::max(-limit, std::min(limit, angles[i]));
    m.motors[i]->setPositionTarget(static_cast<btScalar>(q), kp);
    m.motors[i]->setVelocityTarget(static_cast<btScalar>(velocities.empty() ? 0.0 : velocities[i]), kd);
  }
}

void SnakeWorld::step()
{
  Impl& m = *impl_;
  if (m.blown_up)
    return;  // a broken state is never integrated further; reset() recovers
  const btScalar dt = static_cast<btScalar>(m.snake.physics.time_step);
  if (m.obstacle_bodies)
    m.obstacle_bodies->moveTo(static_cast<double>(m.steps + 1) * m.snake.physics.time_step);
  if (m.snake.physics.momentum_correction)
  {
    const Momenta before = m.momenta();
    m.world->stepSimulation(dt, 0, dt);
    m.correctMomentum(before);
  }
  else
  {
    m.world->stepSimulation(dt, 0, dt);
  }
  ++m.steps;
  m.checkHealth();
}

double SnakeWorld::headX() const { return impl_->colliders.front()->getWorldTransform().getOrigin().x(); }
double SnakeWorld::headY() const { return impl_->colliders.front()->getWorldTransform().getOrigin().y(); }

double SnakeWorld::headYaw() const
{
  const btMatrix3x3& r = impl_->colliders.front()->getWorldTransform().getBasis();
  double yaw = std::atan2(static_cast<double>(r[1][0]), static_cast<double>(r[0][0]));
  if (yaw <= -M_PI)
    yaw = M_PI;
  return yaw;
}

std::vector<double> SnakeWorld::jointAngles() const
{
  std::vector<double> q(static_cast<std::size_t>(impl_->body->getNumLinks()));
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = impl_->body->getJointPos(impl_->mb_of_joint[i]);
  return q;
}

std::vector<double> SnakeWorld::jointTorques() const
{
  std::vector<double> torques;
  torques.reserve(impl_->motors.size());
  for (const auto& motor : impl_->motors)
    torques.push_back(static_cast<double>(motor->getAppliedImpulse(0)) / impl_->snake.physics.time_step);
  return torques;
}

std::vector<LinkPose> SnakeWorld::linkPoses() const
{
  std::vector<LinkPose> poses;
  poses.reserve(impl_->colliders.size());
  for (const auto& collider : impl_->colliders)
  {
    const btTransform& tr = collider->getWorldTransform();
    const btQuaternion q = tr.getRotation();
    poses.push_back(LinkPose{tr.getOrigin().x(), tr.getOrigin().y(), tr.getOrigin().z(), q.x(), q.y(), q.z(), q.w()});
  }
  return poses;
}

double SnakeWorld::time() const { return static_cast<double>(impl_->steps) * impl_->snake.physics.time_step; }
bool SnakeWorld::blownUp() const { return impl_->blown_up; }
const SnakeConfig& SnakeWorld::snakeConfig() const { return impl_->snake; }
const TerrainConfig& SnakeWorld::terrainConfig() const { return impl_->terrain; }

}  // namespace snake_ddqn
