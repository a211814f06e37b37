// The 120 Hz model's momentum correction: what a step's integration added to the snake's horizontal
// momentum, vertical angular momentum and centre of mass beyond the drag is taken back (SnakeWorld::step()).
#include <cstddef>
#include <vector>

#include "snake_world_impl.h"

namespace snake_ddqn
{
Momenta SnakeWorld::Impl::momenta() const
{
  Momenta out;
  // Link velocities in each link's own frame: [0] = the base, [i + 1] = multibody link i.
  const std::size_t frames = static_cast<std::size_t>(body->getNumLinks()) + 1;
  std::vector<btVector3> omega(frames), velocity(frames);
  body->compTreeLinkVelocities(omega.data(), velocity.data());
  const std::size_t n = colliders.size();
  std::vector<btVector3> r(n), v(n), w(n), spin(n);  // spin = I w, the link's own angular momentum
  const double mass = snake.body.link_mass;
  const btVector3 inertia = body->getBaseInertia();  // every link has the same shape and mass
  const btScalar per_link = static_cast<btScalar>(1.0 / static_cast<double>(n));
  for (std::size_t b = 0; b < n; ++b)
  {
    const btTransform& tr = colliders[b]->getWorldTransform();
    const std::size_t frame = static_cast<std::size_t>(mb_of_body[b] + 1);
    r[b] = tr.getOrigin();
    v[b] = tr.getBasis() * velocity[frame];
    w[b] = tr.getBasis() * omega[frame];
    spin[b] = tr.getBasis() * (inertia * omega[frame]);
    out.com += r[b] * per_link;
    out.com_velocity += v[b] * per_link;
  }
  // Bullet's drag on a multibody link: force -m k v (1 + |v|), torque -k I w (1 + |w|), k the damping.
  const double dt = snake.physics.time_step;
  const double k_linear = terrain.linear_damping;
  const double k_angular = terrain.angular_damping;
  for (std::size_t b = 0; b < n; ++b)
  {
    const btVector3 d = r[b] - out.com;
    const btVector3 u = v[b] - out.com_velocity;
    const btVector3 izz_axis = colliders[b]->getWorldTransform().getBasis() *
                               (inertia * (colliders[b]->getWorldTransform().getBasis().transpose() * btVector3(0, 0, 1)));
    out.angular_z += mass * (d.x() * u.y() - d.y() * u.x()) + spin[b].z();
    out.inertia_zz += mass * (d.x() * d.x() + d.y() * d.y()) + izz_axis.z();
    const btVector3 force = -v[b] * static_cast<btScalar>(mass * k_linear * (1.0 + v[b].length()));
    const btVector3 torque = -spin[b] * static_cast<btScalar>(k_angular * (1.0 + w[b].length()));
    out.drag_velocity += force * static_cast<btScalar>(dt / (mass * static_cast<double>(n)));
    out.drag_angular_z += (d.x() * force.y() - d.y() * force.x() + torque.z()) * dt;
  }
  return out;
}

void SnakeWorld::Impl::correctMomentum(const Momenta& before)
{
  // The constraint solve (contacts, friction, motors) conserves momentum up to the friction it applies, so
  // it is left alone. What the unconstrained update changed beyond the drag, and what the position update
  // changed at all, is integration error (O(dt)); it goes away as a rigid velocity change of the whole body.
  const Momenta after = momenta();
  btVector3 velocity_error = (after_unconstrained.com_velocity - before.com_velocity - before.drag_velocity) +
                             (after.com_velocity - before_positions.com_velocity);
  velocity_error.setZ(0);
  const double angular_error = (after_unconstrained.angular_z - before.angular_z - before.drag_angular_z) +
                               (after.angular_z - before_positions.angular_z);
  const btVector3 spin_correction(0, 0, static_cast<btScalar>(-angular_error / after.inertia_zz));  // [rad/s]
  // A rotation about the vertical through the COM: base omega + dw, base velocity + dw x (base - COM).
  body->setBaseVel(body->getBaseVel() - velocity_error + spin_correction.cross(body->getBasePos() - after.com));
  body->setBaseOmega(body->getBaseOmega() + spin_correction);
  // The COM must move by dt times its (corrected) velocity; the first-order position update leaves a
  // residual, moved back with the base.
  const btScalar dt = static_cast<btScalar>(snake.physics.time_step);
  btVector3 position_error = after.com - before.com - (after.com_velocity - velocity_error) * dt;
  position_error.setZ(0);
  btTransform base = body->getBaseWorldTransform();
  base.setOrigin(base.getOrigin() - position_error);
  body->setBaseWorldTransform(base);
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

}  // namespace snake_ddqn
