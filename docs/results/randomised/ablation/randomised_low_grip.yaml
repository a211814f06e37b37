terrain_randomisation:
  ranges:
    friction: [0.3, 0.8]
    anisotropy_along: [0.05, 0.3]
    anisotropy_side: [0.5, 0.8]
    linear_damping: [0.0, 1.0]
    angular_damping: [0.0, 1.0]
