# The terrain sweep (terrain_sweep, scripts/terrain_sweep.sh): a grid of terrains made from the contact
# parameters the gaits depend on. Every cell is base_terrain with the axes' values; the grid is every
# combination of them. Every policy meets the same episodes (starts and goals) in every cell.
base_terrain: default   # rolling and spinning friction, restitution, damping and contact from this terrain
episodes: 50            # per cell and policy [1]
seed: 2021              # episode i of every cell resets with episodeSeed(seed, i), like evaluate_node [1]
axes:
  # Coulomb friction between belly and ground [1]; the five paper terrains span 0.35 (metallic) - 0.8 (concrete)
  friction: [0.2, 0.35, 0.5, 0.65, 0.8]
  # friction scale along the body: how much the belly's wheels drag when it slides forwards [1]
  # (paper terrains 0.05 - 0.17)
  anisotropy_along: [0.05, 0.1, 0.15, 0.2, 0.3]
  # friction scale sideways: the grip the serpentines push against [1] (paper terrains 0.6 - 1.0)
  anisotropy_side: [0.5, 1.0]
