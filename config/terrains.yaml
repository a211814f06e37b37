# Ground surfaces (snake_ddqn::TerrainConfig). Add your own in a file of the same layout and pass it
# with --terrains (snake_probe) or ~terrains_file (nodes).
#   friction           Coulomb coefficient ground-belly [1]
#   anisotropy_along   friction scale along the body (belly scales / passive wheels) [1]
#   anisotropy_side    friction scale sideways [1]
#   rolling_friction, spinning_friction  [m]
#   restitution        [1]
#   linear_damping, angular_damping  viscous drag of the medium on every link [1/s]
#   contact_stiffness, contact_damping  soft ground (sinkage); 0 and 0 = rigid [N/m], [N s/m]
terrains:
  concrete:
    friction: 0.8
    anisotropy_along: 0.1
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.0
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
  default:
    friction: 0.6
    anisotropy_along: 0.1
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.0
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
  metallic:
    friction: 0.35
    anisotropy_along: 0.1
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.1
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
  mud:
    friction: 0.5
    anisotropy_along: 0.2
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.0
    linear_damping: 0.5
    angular_damping: 0.5
    contact_stiffness: 20000.0
    contact_damping: 500.0
  wooden:
    friction: 0.45
    anisotropy_along: 0.1
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.05
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
