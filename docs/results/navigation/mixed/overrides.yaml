# config/planner_mixed_walls.yaml, the shipped obstacle model's weights as the start, less exploration
navigation:
  enabled: true
task:
  obstacles: random_mixed_walls
training:
  init_weights: /work/main/models/obstacles.pt
agent:
  epsilon_initial: 0.3
