# Ground surfaces (snake_ddqn::TerrainConfig), after the five CoppeliaSim floors of the paper (Sec. IV).
# Add your own in a file of the same layout and pass it with --terrains (snake_probe) or ~terrains_file
# (nodes).
#   friction           Coulomb coefficient ground-belly [1]
#   anisotropy_along   friction scale along the body (belly scales / passive wheels) [1]
#   anisotropy_side    friction scale sideways [1]
#   rolling_friction, spinning_friction  [m]
#   restitution        [1]
#   linear_damping, angular_damping  viscous drag of the medium on every link [1/s]
#   contact_stiffness, contact_damping  soft ground (sinkage); 0 and 0 = rigid [N/m], [N s/m]
#
# Where the numbers come from:
# - friction: handbook dry sliding coefficients of a polymer/rubber belly on the surface (e.g. the
#   Engineering ToolBox tables): rubber on dry concrete 0.6-0.85, on wood ~0.4-0.5, polymer on smooth
#   steel 0.3-0.4; mud: wet soil against plastic ~0.5. "default" is the generic floor of the simulator,
#   taken between wood and concrete.
# - anisotropy: the belly is modelled as passive wheels/scales (as on Hirose's ACM snakes): along the
#   body (and up it) the effective coefficient is friction * anisotropy_along, i.e. rolling/scale drag of
#   0.02-0.14; sideways the full Coulomb friction. Smooth steel lets wheels roll most freely (but they
#   also skid sideways more: anisotropy_side 0.6), rough concrete and wood least; in mud the wheels sink
#   and plough. Lateral undulation speed and turning rate depend mostly on this ratio (physics-probe
#   notes: 0.01 -> 0.49 m/s, 0.3 -> 0.15 m/s); on hard floors Coulomb friction itself changes little,
#   as the normal force scales every friction force alike.
# - mud: viscous drag (Bullet multibody drag force per link m v d (1 + |v|)) and a soft contact that
#   lets the links sink a few millimetres.
# - rolling/spinning friction stay 0: the links are boxes (they slide, not roll), and every non-zero value
#   adds solver rows per contact (slower physics).
# gait_tuner measures what every gait does on each of these terrains.
terrains:
  concrete:
    friction: 0.8
    anisotropy_along: 0.17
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
    anisotropy_along: 0.05
    anisotropy_side: 0.6
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.1
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
  mud:
    friction: 0.5
    anisotropy_along: 0.15
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.0
    linear_damping: 1.0
    angular_damping: 1.0
    contact_stiffness: 3000.0
    contact_damping: 100.0
  wooden:
    friction: 0.45
    anisotropy_along: 0.13
    anisotropy_side: 1.0
    rolling_friction: 0.0
    spinning_friction: 0.0
    restitution: 0.05
    linear_damping: 0.0
    angular_damping: 0.0
    contact_stiffness: 0.0
    contact_damping: 0.0
