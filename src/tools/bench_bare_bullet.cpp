// Benchmark, the reference loop: the snake of config/snake.yaml on one terrain of
// config/terrains.yaml built directly with Bullet (btMultiBody, the same links, joints, position motors,
// ground plane, contact parameters and solver settings as SnakeWorld), stepped with the joint targets of
// bench::BenchGait. No project code: the YAML files are read with yaml-cpp here, so the loop shows what
// Bullet alone costs and bench_physics's SnakeWorld figure divided by this one is our simulator's overhead.
//
//   bench_bare_bullet --config DIR [--terrain NAME] [--actions N] [--reps R] [--gait G]
// (--gait 0..2 runs that gait only; default: the fixed pseudo-random sequence bench::gaitOfAction).
// Prints RESULT lines: bare_steps_per_s (wall), bare_cpu_steps_per_s (thread CPU time), bare_rtf, and the
// final head position of the last repetition (bare_head_x/y [m]), which must equal SnakeWorld's under the
// same targets if the two build the same world.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-variable"
#pragma GCC diagnostic ignored "-Wreorder"
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#pragma GCC diagnostic pop

#include "bench_common.h"

namespace
{
using snake_ddqn::bench::GaitTable;

/// What the bare world needs from the three YAML files.
struct BareConfig
{
  double dt = 1.0 / 240.0;
  int iterations = 5;
  double gravity = 9.81;
  int links = 11;
  double length = 0.1, width = 0.06, height = 0.06, mass = 0.2;
  double joint_limit = 1.2, torque = 2.5, kp = 0.5, kd = 1.0, max_velocity = 6.0;
  bool first_pitch = true;
  double friction = 0.6, along = 0.1, side = 1.0, rolling = 0.0, spinning = 0.0, restitution = 0.0;
  double linear_damping = 0.0, angular_damping = 0.0, stiffness = 0.0, damping = 0.0;
  GaitTable gaits;
};

BareConfig loadConfig(const std::string& dir, const std::string& terrain)
{
  BareConfig c;
  const YAML::Node snake = YAML::LoadFile(dir + "/snake.yaml");
  c.dt = snake["physics"]["time_step"].as<double>();
  c.iterations = snake["physics"]["solver_iterations"].as<int>();
  c.gravity = snake["physics"]["gravity"].as<double>();
  const YAML::Node body = snake["body"];
  c.links = body["link_count"].as<int>();
  c.length = body["link_length"].as<double>();
  c.width = body["link_width"].as<double>();
  c.height = body["link_height"].as<double>();
  c.mass = body["link_mass"].as<double>();
  c.joint_limit = body["joint_limit"].as<double>();
  c.torque = body["motor_torque_limit"].as<double>();
  c.kp = body["motor_position_gain"].as<double>();
  c.kd = body["motor_velocity_gain"].as<double>();
  c.max_velocity = body["motor_max_velocity"].as<double>();
  c.first_pitch = body["first_joint_is_pitch"].as<bool>();
  const YAML::Node t = YAML::LoadFile(dir + "/terrains.yaml")["terrains"][terrain];
  if (!t)
    throw std::runtime_error("no terrain '" + terrain + "' in " + dir + "/terrains.yaml");
  c.friction = t["friction"].as<double>();
  c.along = t["anisotropy_along"].as<double>();
  c.side = t["anisotropy_side"].as<double>();
  c.rolling = t["rolling_friction"].as<double>();
  c.spinning = t["spinning_friction"].as<double>();
  c.restitution = t["restitution"].as<double>();
  c.linear_damping = t["linear_damping"].as<double>();
  c.angular_damping = t["angular_damping"].as<double>();
  c.stiffness = t["contact_stiffness"].as<double>();
  c.damping = t["contact_damping"].as<double>();
  const YAML::Node g = YAML::LoadFile(dir + "/gaits.yaml");
  c.gaits.frequency = g["frequency"].as<double>();
  c.gaits.action_duration = g["action_duration"].as<double>();
  c.gaits.transition_time = g["transition_time"].as<double>();
  const char* names[3] = { "rectilinear", "left_serpentine", "right_serpentine" };
  for (int i = 0; i < 3; ++i)
  {
    const YAML::Node gait = g["gaits"][names[i]];
    for (int group = 0; group < 2; ++group)
    {
      const YAML::Node w = gait[group == 0 ? "pitch" : "yaw"];
      snake_ddqn::bench::Wave& wave = group == 0 ? c.gaits.pitch[i] : c.gaits.yaw[i];
      wave.amplitude = w["amplitude"].as<double>();
      wave.offset = w["offset"].as<double>();
      wave.phase_lag = w["phase_lag"].as<double>();
    }
  }
  c.gaits.joints = c.links - 1;
  c.gaits.first_joint_is_pitch = c.first_pitch;
  return c;
}

/// The Bullet objects of one snake world, in creation order (destroyed in reverse).
struct BareWorld
{
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<btBoxShape> box;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  ///< [0] = head
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;       ///< [j] = joint j (0 at the head)

  BareWorld(const BareConfig& c, double x, double y, double yaw);
  ~BareWorld();
  BareWorld(const BareWorld&) = delete;
  BareWorld& operator=(const BareWorld&) = delete;
};

BareWorld::BareWorld(const BareConfig& c, double x, double y, double yaw)
{
  configuration = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                     configuration.get());
  world->setGravity(btVector3(0, 0, btScalar(-c.gravity)));
  world->getSolverInfo().m_numIterations = c.iterations;
  world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, ground_shape.get());
  ground = std::make_unique<btRigidBody>(info);
  ground->setFriction(btScalar(c.friction));
  ground->setRestitution(btScalar(c.restitution));
  ground->setRollingFriction(btScalar(c.rolling));
  ground->setSpinningFriction(btScalar(c.spinning));
  if (c.stiffness > 0.0)
    ground->setContactStiffnessAndDamping(btScalar(c.stiffness), btScalar(c.damping));
  world->addRigidBody(ground.get(), 1, 2);

  // Base = the middle link; the head side hangs off it first (outwards), then the tail side.
  const int joints = c.links - 1;
  const int base = (c.links - 1) / 2;
  box = std::make_unique<btBoxShape>(btVector3(btScalar(c.length / 2), btScalar(c.width / 2), btScalar(c.height / 2)));
  box->setMargin(btScalar(0.1 * std::min({ c.length, c.width, c.height }) / 2));
  btVector3 inertia(0, 0, 0);
  box->calculateLocalInertia(btScalar(c.mass), inertia);
  body = std::make_unique<btMultiBody>(joints, btScalar(c.mass), inertia, false, false);
  std::vector<int> link_of(static_cast<std::size_t>(c.links), -1);   // multibody link of body link b
  std::vector<int> link_of_joint(static_cast<std::size_t>(joints), -1);
  const btScalar half = btScalar(c.length / 2);
  int next = 0;
  auto add = [&](int b, int parent_b, int joint) {
    const bool pitch = ((joint % 2) == 0) == c.first_pitch;
    const bool head_side = b < parent_b;
    const btScalar sign = head_side ? 1 : -1;
    const btVector3 axis = pitch ? btVector3(0, sign, 0) : btVector3(0, 0, sign);
    const btVector3 offset(head_side ? half : -half, 0, 0);
    const int parent = parent_b == base ? -1 : link_of[static_cast<std::size_t>(parent_b)];
    body->setupRevolute(next, btScalar(c.mass), inertia, parent, btQuaternion::getIdentity(), axis, offset, offset,
                        true);
    link_of[static_cast<std::size_t>(b)] = next;
    link_of_joint[static_cast<std::size_t>(joint)] = next;
    ++next;
  };
  for (int b = base - 1; b >= 0; --b)
    add(b, b + 1, b);
  for (int b = base + 1; b < c.links; ++b)
    add(b, b - 1, b - 1);
  body->setHasSelfCollision(false);
  body->setLinearDamping(btScalar(c.linear_damping));
  body->setAngularDamping(btScalar(c.angular_damping));
  body->setCanSleep(false);
  body->finalizeMultiDof();

  const btVector3 forward(btScalar(std::cos(yaw)), btScalar(std::sin(yaw)), 0);
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(btScalar(x), btScalar(y), btScalar(c.height / 2)) - forward * btScalar(base * c.length));
  pose.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw)));
  body->setBaseWorldTransform(pose);
  for (int i = 0; i < joints; ++i)
  {
    body->setJointPos(i, 0);
    body->setJointVel(i, 0);
  }
  body->setBaseVel(btVector3(0, 0, 0));
  body->setBaseOmega(btVector3(0, 0, 0));
  world->addMultiBody(body.get(), 2, 1);
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body->forwardKinematics(world_to_local, local_origin);

  for (int b = 0; b < c.links; ++b)
  {
    const int link = b == base ? -1 : link_of[static_cast<std::size_t>(b)];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    collider->setCollisionShape(box.get());
    collider->setFriction(1);
    collider->setRestitution(1);
    collider->setRollingFriction(0);
    collider->setSpinningFriction(0);
    collider->setAnisotropicFriction(btVector3(btScalar(c.along), btScalar(c.side), btScalar(c.along)),
                                     btCollisionObject::CF_ANISOTROPIC_FRICTION);
    collider->setActivationState(DISABLE_DEACTIVATION);
    world->addCollisionObject(collider.get(), 2, 1);
    if (link < 0)
      body->setBaseCollider(collider.get());
    else
      body->getLink(link).m_collider = collider.get();
    colliders.push_back(std::move(collider));
  }
  body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);

  for (int j = 0; j < joints; ++j)
  {
    auto motor = std::make_unique<btMultiBodyJointMotor>(body.get(), link_of_joint[static_cast<std::size_t>(j)], 0,
                                                         btScalar(c.torque * c.dt));
    motor->setPositionTarget(0, btScalar(c.kp));
    motor->setVelocityTarget(0, btScalar(c.kd));
    motor->setRhsClamp(btScalar(c.max_velocity));
    world->addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
  }
}

BareWorld::~BareWorld()
{
  for (auto it = motors.rbegin(); it != motors.rend(); ++it)
    world->removeMultiBodyConstraint(it->get());
  for (auto it = colliders.rbegin(); it != colliders.rend(); ++it)
    world->removeCollisionObject(it->get());
  world->removeMultiBody(body.get());
  world->removeRigidBody(ground.get());
}

}  // namespace

int main(int argc, char** argv)
{
  std::string dir, terrain = "default";
  int actions = 20, reps = 7, only_gait = -1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--config")
      dir = value();
    else if (a == "--terrain")
      terrain = value();
    else if (a == "--actions")
      actions = std::atoi(value().c_str());
    else if (a == "--reps")
      reps = std::atoi(value().c_str());
    else if (a == "--gait")
      only_gait = std::atoi(value().c_str());
    else
    {
      std::cerr << "usage: bench_bare_bullet --config DIR [--terrain NAME] [--actions N] [--reps R] [--gait G]\n";
      return 2;
    }
  }
  if (dir.empty() || actions < 1 || reps < 1 || only_gait < -1 || only_gait > 2)
  {
    std::cerr << "bench_bare_bullet: --config DIR is required; --actions and --reps must be >= 1, --gait 0..2\n";
    return 2;
  }
  const BareConfig c = loadConfig(dir, terrain);
  const int steps_per_action = static_cast<int>(std::lround(c.gaits.action_duration / c.dt));
  const btScalar dt = btScalar(c.dt);
  const btScalar kp = btScalar(c.kp), kd = btScalar(c.kd);
  std::vector<double> wall_rates, cpu_rates;
  std::vector<double> q, q_next;
  double head_x = 0.0, head_y = 0.0;
  for (int r = 0; r < reps; ++r)
  {
    BareWorld w(c, 0.0, 0.0, 0.0);
    snake_ddqn::bench::BenchGait gait(c.gaits);
    long long steps = 0;
    const double wall0 = snake_ddqn::bench::wallSeconds();
    const double cpu0 = snake_ddqn::bench::threadCpuSeconds();
    for (int a = 0; a < actions; ++a)
    {
      gait.select(only_gait >= 0 ? only_gait : snake_ddqn::bench::gaitOfAction(static_cast<std::uint64_t>(a)),
                  steps * c.dt);
      for (int n = 0; n < steps_per_action; ++n, ++steps)
      {
        const double t = steps * c.dt;
        gait.command(t, q);
        gait.command(t + c.dt, q_next);
        for (std::size_t j = 0; j < q.size(); ++j)
        {
          const double target = std::max(-c.joint_limit, std::min(c.joint_limit, q[j]));
          w.motors[j]->setPositionTarget(btScalar(target), kp);
          w.motors[j]->setVelocityTarget(btScalar((q_next[j] - q[j]) / c.dt), kd);
        }
        w.world->stepSimulation(dt, 0, dt);
      }
    }
    const double cpu = snake_ddqn::bench::threadCpuSeconds() - cpu0;
    const double wall = snake_ddqn::bench::wallSeconds() - wall0;
    wall_rates.push_back(steps / wall);
    cpu_rates.push_back(steps / cpu);
    head_x = w.colliders.front()->getWorldTransform().getOrigin().x();
    head_y = w.colliders.front()->getWorldTransform().getOrigin().y();
  }
  using snake_ddqn::bench::median;
  using snake_ddqn::bench::printResult;
  printResult("bare_steps_per_s", median(wall_rates), "steps/s");
  printResult("bare_cpu_steps_per_s", median(cpu_rates), "steps/s");
  printResult("bare_rtf", median(wall_rates) * c.dt, "x");
  printResult("bare_head_x", head_x, "m");
  printResult("bare_head_y", head_y, "m");
  return 0;
}
