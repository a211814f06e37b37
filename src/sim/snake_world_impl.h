// SnakeWorld's private state: the Bullet objects of one snake world, shared by snake_world.cpp (building,
// stepping, reading) and momentum_correction.cpp (the 120 Hz model's momentum correction).
#ifndef SNAKE_DDQN_SIM_SNAKE_WORLD_IMPL_H
#define SNAKE_DDQN_SIM_SNAKE_WORLD_IMPL_H

#include <functional>
#include <memory>
#include <vector>

#include "bullet.h"
#include "obstacle_bodies.h"
#include "snake_ddqn/sim/snake_world.h"

namespace snake_ddqn
{
/// Calls `hook(phase)` between the three phases of a Bullet step (the unconstrained velocity update, the
/// constraint solve, the position update), where the momentum correction measures what each phase did.
class PhasedWorld : public btMultiBodyDynamicsWorld
{
public:
  enum Phase
  {
    AFTER_UNCONSTRAINED_UPDATE,
    BEFORE_POSITION_UPDATE
  };
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  std::function<void(Phase)> hook;

  void solveExternalForces(btContactSolverInfo& info) override
  {
    btMultiBodyDynamicsWorld::solveExternalForces(info);
    if (hook)
      hook(AFTER_UNCONSTRAINED_UPDATE);
  }
  void integrateTransforms(btScalar dt) override
  {
    if (hook)
      hook(BEFORE_POSITION_UPDATE);
    btMultiBodyDynamicsWorld::integrateTransforms(dt);
  }
};

/// The snake's horizontal momentum at one instant, all links of equal mass.
struct Momenta
{
  btVector3 com{ 0, 0, 0 };       ///< centre of mass [m]
  btVector3 com_velocity{ 0, 0, 0 };  ///< linear momentum / total mass [m/s]
  double angular_z = 0.0;         ///< vertical angular momentum about the COM [kg m^2/s]
  double inertia_zz = 0.0;        ///< vertical moment of inertia about the COM [kg m^2]
  btVector3 drag_velocity{ 0, 0, 0 };  ///< what the medium's drag changes com_velocity by over one step [m/s]
  double drag_angular_z = 0.0;    ///< what the drag changes angular_z by over one step [kg m^2/s]
};

/// All Bullet objects, declared in creation order (so that, were they destroyed implicitly, the world
/// would go after what it holds); teardown() removes everything from the world in reverse order first.
struct SnakeWorld::Impl
{
  Impl(const SnakeConfig& snake_config, const TerrainConfig& terrain_config)
    : snake(snake_config), terrain(terrain_config)
  {
  }
  ~Impl() { teardown(); }

  void build(double x, double y, double yaw);
  void teardown();
  /// Updates blown_up from the state after a step.
  void checkHealth();
  Momenta momenta() const;
  /// Removes what the step just taken added to the horizontal momentum, the vertical angular momentum and
  /// the COM position beyond the drag (see step()); `before` = momenta() before the step.
  void correctMomentum(const Momenta& before);

  SnakeConfig snake;
  TerrainConfig terrain;

  std::unique_ptr<btDefaultCollisionConfiguration> collision_configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<PhasedWorld> world;
  std::unique_ptr<btCollisionShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<btBoxShape> link_shape;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  ///< [b] = body link b, [0] = head
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;       ///< one per joint
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<Obstacle> obstacle_list;
  std::unique_ptr<ObstacleBodies> obstacle_bodies;  ///< null without obstacles
  bool has_plant = false;  ///< the camera's goal marker (not a Bullet body)
  PlantConfig plant;
  PlanePoint plant_at;

  int base_body = 0;              ///< body link (0 = head) that is the multibody's base
  std::vector<int> mb_of_body;    ///< multibody link index of body link b (-1 for the base)
  std::vector<int> mb_of_joint;   ///< multibody link index whose joint is snake joint j
  long long steps = 0;
  bool blown_up = false;
  std::vector<btVector3> previous_positions;  ///< link origins after the previous step [m]
  Momenta after_unconstrained, before_positions;  ///< momenta() at the two phases of the current step
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_SNAKE_WORLD_IMPL_H
