task:
  obstacles: random_walls_moving   # training among planks and wall pieces and two moving obstacles
