# The `default` terrain of config/terrains.yaml with every friction value 0 (physics_exploration.md, part 1):
# no horizontal contact force, so the snake's centre of mass must not move horizontally.
terrains:
  default:
    friction: 0.0
    anisotropy_along: 0.1
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.0
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
