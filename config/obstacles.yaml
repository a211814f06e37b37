# Obstacle layouts of the obstacle task (snake_ddqn::ObstacleLayoutLibrary): which obstacles an episode has.
# Add your own in a file of the same layout; scripts/plot_layout.py draws the maps. Each layout is one of
#   random: obstacles drawn from the episode's seed around the task's random start and goal, so every policy
#           and every terrain meets the same layouts. Keys (absent ones keep these defaults):
#     count            obstacles [1]                                       (6)
#     shapes           drawn uniformly from [box, cylinder]                ([box, cylinder])
#     box_side         [min, max] of a box's length and of its width, each drawn on its own [m]   ([0.2, 0.5])
#     box_length       [min, max] of a box's length (along its yaw) instead of box_side, which then gives its
#                      width only: planks and wall pieces [m]                             (absent: box_side)
#     cylinder_radius  [min, max] [m]                                      ([0.1, 0.25])
#     height           of every obstacle [m]                               (0.3)
#     moving           how many of `count` move (the last ones drawn) [1]  (0)
#     motions          drawn uniformly from [segment, circle]              ([segment, circle])
#     speed            [min, max] along the path [m/s]                     ([0.05, 0.15])
#     path_length      [min, max]: a segment's length or a circle's radius [m]   ([0.5, 1.5])
#     clearance        no footprint, anywhere on its path, this close to the goal or to the snake's start body
#                      (the 1.1 m from the head back along its heading) [m]        (0.5)
#     on_line          how many of the static ones (the first drawn) stand across the straight line from the
#                      start's head to the goal, their centre on it; where the line has no room for one
#                      (short, or over the start body) it is placed anywhere [1]   (0)
#     line_offset      how far such a centre may lie to either side of that line [m]   (0.2)
#     Every obstacle lies inside the arena over its whole path. A draw that leaves no path to the goal (a grid
#     of 0.05 m cells, obstacles grown by 0.15 m: the snake's half width 0.03 m and its gait's sway) is drawn
#     again from a seed of its own; the static obstacles come first, so random_moving below has the very
#     obstacles of random_static plus two moving ones (unless a redraw).
#   map: a fixed map with its own start {x, y, yaw} [m, m, rad] (the head; the body lies straight behind it),
#        goal {x, y} [m] and obstacles, each with the keys of snake_ddqn::Obstacle:
#        shape (box | cylinder), x, y (centre at time 0) [m], yaw (box: heading of its length) [rad],
#        length, width (box) [m], radius (cylinder) [m], height [m], motion (static | segment | circle),
#        to_x, to_y (segment: the far end, back and forth) [m], centre_x, centre_y (circle: its centre,
#        counter-clockwise) [m], speed [m/s]. Absent keys keep: box, 0 m, yaw 0, 0.2 x 0.2 (radius 0.1) x 0.3,
#        static, speed 0.
#
# The numbers of the maps (arena [-3, 3] x [-2, 2] m of config/task.yaml):
# - The snake is 1.1 m long and 0.06 m wide; its serpentine gaits sway about +-0.15 m and turn on a circle of
#   0.7-0.8 m radius (gaits.yaml: 0.28-0.54 m/s at 19-42 deg/s), rectilinear goes straight at 0.16-0.26 m/s.
#   So gaps are 0.8 m wide and the corridor 1.0 m (a 0.75 m turn through its bend keeps 0.4 m from its inner
#   corner).
# - Start near x = -1.8 heading +x (the body then reaches back to x = -2.9, inside the arena), goal near
#   x = +2.2: 4 m apart, and the goal counts as reached within 1.0 m, so the obstacles stand between x = -1
#   and x = 1 where they block the straight line.
# - Walls and posts are 0.3 m high (the snake cannot climb them) and walls 0.1 m thick. A box's length lies
#   along its yaw: with yaw 0 a wall across x is 0.1 m long and as wide as its span in y.
layouts:
  # Six static boxes and cylinders anywhere in the arena (the issue's first target: 6 random static).
  random_static:
    random:
      count: 6                     # the issue's first target [1]
      shapes: [box, cylinder]      # both kinds the ray sensor must tell apart
      box_side: [0.2, 0.5]         # 0.2-0.5 m: from a brick to a crate; the widest is half the snake long [m]
      cylinder_radius: [0.1, 0.25] # posts to barrels [m]
      height: 0.3                  # five times the links' 0.06 m height: the snake cannot climb them [m]
      moving: 0                    # all static [1]
      clearance: 0.5               # room for the sway (0.15 m) and a first turn around the start body; an
                                   # obstacle may stand inside the goal's 1.0 m radius, not on the goal [m]
  # The same six plus two moving ones (the issue's second target: 2 moving added).
  random_moving:
    random:
      count: 8                     # random_static's six plus two [1]
      shapes: [box, cylinder]      # as random_static
      box_side: [0.2, 0.5]         # as random_static [m]
      cylinder_radius: [0.1, 0.25] # [m]
      height: 0.3                  # as random_static [m]
      moving: 2                    # the last two of the eight: the issue's second target [1]
      motions: [segment, circle]   # back and forth, or round
      speed: [0.05, 0.15]          # below the snake's 0.16-0.54 m/s, so it can get out of the way [m/s]
      path_length: [0.5, 1.5]      # a segment 0.5-1.5 m long or a circle of that radius [m]
      clearance: 0.5               # [m], as random_static, over the whole path of a moving one
  # Six static ones, three of them across the straight line to the goal: uniform placement (random_static)
  # rarely stands in the way, so a policy that ignores obstacles reaches the goal nearly as often there; here
  # every episode must go around something. Larger than random_static's, so that sliding along does not do.
  random_blocking:
    random:
      count: 6                     # as random_static [1]
      shapes: [box, cylinder]      # as random_static
      box_side: [0.3, 0.8]         # up to a 0.8 m crate: wider than the serpentine's 0.3 m sway [m]
      cylinder_radius: [0.15, 0.3] # [m]
      height: 0.3                  # as random_static [m]
      moving: 0                    # all static [1]
      clearance: 0.5               # as random_static [m]
      on_line: 3                   # half of them in the way [1]
      line_offset: 0.1             # a centre at most 0.1 m off the line, less than the smallest half size: the
                                   # line always crosses it [m]
  # random_blocking's six and two moving ones (random_moving's motions and speeds): what a policy meets that
  # must go around obstacles in its way and let moving ones pass (a training layout).
  random_blocking_moving:
    random:
      count: 8                     # random_blocking's six plus two [1]
      shapes: [box, cylinder]      # as random_blocking
      box_side: [0.3, 0.8]         # as random_blocking [m]
      cylinder_radius: [0.15, 0.3] # [m]
      height: 0.3                  # [m]
      moving: 2                    # the last two of the eight [1]
      motions: [segment, circle]   # as random_moving
      speed: [0.05, 0.15]          # as random_moving [m/s]
      path_length: [0.5, 1.2]      # random_moving's 1.5 m circle would not fit with a 0.8 m crate [m]
      clearance: 0.5               # [m]
      on_line: 3                   # as random_blocking [1]
      line_offset: 0.1             # [m]
  # random_blocking_moving with planks and wall pieces up to 2 m long besides crates and posts: what a policy
  # meets that must go around the end of a wall as well as around a crate, and let moving ones pass (a
  # training layout).
  random_walls_moving:
    random:
      count: 8                     # as random_blocking_moving [1]
      shapes: [box, cylinder]      # as random_blocking
      box_length: [0.3, 2.0]       # from a crate to a wall piece two thirds of the snake long... [m]
      box_side: [0.1, 0.5]         # ...0.1-0.5 m wide [m]
      cylinder_radius: [0.15, 0.3] # as random_blocking [m]
      height: 0.3                  # [m]
      moving: 2                    # the last two of the eight [1]
      motions: [segment, circle]   # as random_moving
      speed: [0.05, 0.15]          # as random_moving [m/s]
      path_length: [0.5, 0.9]      # a 2 m plank's circle must fit into the arena's half side too [m]
      clearance: 0.5               # [m]
      on_line: 3                   # as random_blocking [1]
      line_offset: 0.05            # [m]: a centre at most 0.05 m off the line, the narrowest half width
  # Long thin walls, static, three of them across the straight line: ways round of several metres, and pockets
  # where two walls meet, drawn afresh each episode (a training layout for the planner in the loop, whose local
  # goal must lead round them; the named maps below are never trained on).
  random_long_walls:
    random:
      count: 7                     # three on the line and four anywhere [1]
      shapes: [box]
      box_length: [1.0, 3.0]       # up to half the arena's length [m]
      box_side: [0.1, 0.2]         # wall thickness [m]
      height: 0.3                  # [m]
      moving: 0                    # all static: the plan is over what stands [1]
      clearance: 0.5               # [m]
      on_line: 3                   # [1]
      line_offset: 0.05            # [m], the thinnest wall's half thickness: the line always crosses it
  # Each episode one of these random layouts, picked from the episode's seed: long ways round and narrow lanes
  # with moving pieces in one training, so that a policy fine-tuned for the one does not forget the other.
  random_mixed_walls:
    mixture: [random_long_walls, random_walls_moving]
  # A wall across the arena at x = 0 with one 0.8 m gap at y in [0.7, 1.5]: the straight line y = 0 is
  # blocked; through the gap the head travels about 3.6 m, around the wall's upper end (outside the arena)
  # about 4.9 m.
  wall_gap:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # tail at x = -2.9 [m, m, rad]
      goal: {x: 2.2, y: 0.0}              # reached from x = 1.2 on, 1.2 m past the wall [m]
      obstacles:
        # y in [-2.0, 0.7]: from the arena's lower edge to the gap [m]
        - {shape: box, x: 0.0, y: -0.65, yaw: 0.0, length: 0.1, width: 2.7, height: 0.3}
        # y in [1.5, 2.0]: from the gap to the upper edge [m]
        - {shape: box, x: 0.0, y: 1.75, yaw: 0.0, length: 0.1, width: 0.5, height: 0.3}
  # A grid of 15 posts (0.1 m across) 0.8 m apart: columns x = -0.8, 0, 0.8, rows y = -1.6 .. 1.6; a post
  # stands on the straight line at every column; between the posts are lanes 0.7 m wide along x (y = +-0.4,
  # +-1.2) and along y. The first column is 1.0 m ahead of the head: room to turn into a lane.
  pegboard:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 2.4, y: 0.0}              # reached from x = 1.4 on, 0.55 m past the last column [m]
      obstacles:
        - {shape: cylinder, x: -0.8, y: -1.6, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: -0.8, y: -0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: -0.8, y: 0.0, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: -0.8, y: 0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: -0.8, y: 1.6, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.0, y: -1.6, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.0, y: -0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.0, y: 0.0, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.0, y: 0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.0, y: 1.6, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.8, y: -1.6, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.8, y: -0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.8, y: 0.0, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.8, y: 0.8, radius: 0.05, height: 0.3}
        - {shape: cylinder, x: 0.8, y: 1.6, radius: 0.05, height: 0.3}
  # An L-shaped corridor 1.0 m wide: along +x at y in [-1.7, -0.7] from the arena's left edge to x = 1.5,
  # then up along +y at x in [0.5, 1.5] to the upper edge. The straight line to the goal crosses the inner
  # wall at x = -1.26; the head travels about 2.8 m along the first leg and 1.6 m up the second.
  corridor_bend:
    map:
      start: {x: -1.8, y: -1.2, yaw: 0.0}  # on the first leg's centre line, tail at x = -2.9 [m, m, rad]
      goal: {x: 1.0, y: 1.4}               # on the second leg's centre line, reached from y = 0.4 on [m]
      obstacles:
        # outer wall of the first leg: y in [-1.8, -1.7], x in [-3.0, 1.6] [m]
        - {shape: box, x: -0.7, y: -1.75, yaw: 0.0, length: 4.6, width: 0.1, height: 0.3}
        # inner wall of the first leg: y in [-0.7, -0.6], x in [-3.0, 0.5] [m]
        - {shape: box, x: -1.25, y: -0.65, yaw: 0.0, length: 3.5, width: 0.1, height: 0.3}
        # inner wall of the second leg: x in [0.4, 0.5], y in [-0.6, 2.0] [m]
        - {shape: box, x: 0.45, y: 0.7, yaw: 0.0, length: 0.1, width: 2.6, height: 0.3}
        # outer wall of the second leg: x in [1.5, 1.6], y in [-1.8, 2.0] [m]
        - {shape: box, x: 1.55, y: 0.1, yaw: 0.0, length: 0.1, width: 3.8, height: 0.3}
  # Two moving obstacles crossing the straight line y = 0 back and forth between y = -1.2 and 1.2 (2.4 m,
  # 0.15 m clear of the arena's edge with their 0.15 m half size). At time 0 both are 1.2 m off the line;
  # the first crosses it at t = 8 s, 24 s, ... when a head at 0.1-0.3 m per action has covered its 1.4 m,
  # the second (faster, the other way) at t = 6 s, 18 s, 30 s, ...
  crossing:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 2.2, y: 0.0}              # reached from x = 1.2 on, 0.4 m past the second [m]
      obstacles:
        # a 0.3 m cube at x = -0.4 (1.4 m ahead of the head), upwards first at 0.15 m/s: 32 s a round trip
        - {shape: box, x: -0.4, y: -1.2, yaw: 0.0, length: 0.3, width: 0.3, height: 0.3, motion: segment,
           to_x: -0.4, to_y: 1.2, speed: 0.15}
        # a cylinder 0.3 m across at x = 0.8, downwards first at 0.2 m/s: 24 s a round trip
        - {shape: cylinder, x: 0.8, y: 1.2, radius: 0.15, height: 0.3, motion: segment, to_x: 0.8, to_y: -1.2,
           speed: 0.2}
  # The maps with long ways round that the global plan is for (docs/navigation.md): a policy that sees only
  # this step's scan and the goal's bearing is trapped or sent the long way. Each goal lies more than 1.14 m
  # from every wall of its map: moved by the task's jitter (up to 0.1 m in x and in y) it stays beyond the goal
  # radius (1.0 m), so it is never reached through a wall.
  # A dead end on the straight line, open towards the start: a U 1.3 m wide inside and 1.3 m deep, its mouth
  # at x = -0.4 (1.4 m ahead of the head) and its bottom at x = 0.9-1.0; too narrow to turn round in on the
  # 0.75 m circle. The plan round an arm on the known map is 4.75 m, the straight line 4.1 m.
  dead_end_line:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 2.3, y: 0.0}              # 1.3 m past the bottom's outer face [m]
      obstacles:
        # arms: x in [-0.4, 0.9] at y = +-0.7 (0.1 m thick) [m]
        - {shape: box, x: 0.25, y: 0.7, yaw: 0.0, length: 1.3, width: 0.1, height: 0.3}
        - {shape: box, x: 0.25, y: -0.7, yaw: 0.0, length: 1.3, width: 0.1, height: 0.3}
        # bottom: x in [0.9, 1.0], y in [-0.75, 0.75] [m]
        - {shape: box, x: 0.95, y: 0.0, yaw: 0.0, length: 0.1, width: 1.5, height: 0.3}
  # The same U turned by 0.45 rad (26 deg) to the left, its mouth centred at (-0.55, -0.2): the straight line
  # from the start enters the mouth at an angle and meets the upper arm and the bottom; the goal lies below
  # and beyond the bottom, so the way round is below the lower arm (a plan of 4.5 m against 4.0 m).
  dead_end_angle:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 2.2, y: -0.3}             # 1.16 m from the bottom's nearest corner [m]
      obstacles:
        # arms, 1.3 m along the U's axis, 0.7 m to either side of it [m]
        - {shape: box, x: -0.269, y: 0.713, yaw: 0.45, length: 1.3, width: 0.1, height: 0.3}
        - {shape: box, x: 0.340, y: -0.548, yaw: 0.45, length: 1.3, width: 0.1, height: 0.3}
        # bottom, 1.35 m along the axis from the mouth, 1.5 m across [m]
        - {shape: box, x: 0.666, y: 0.387, yaw: 0.45, length: 0.1, width: 1.5, height: 0.3}
  # A maze of two half turns: a wall at x = -1.0 from the lower edge to y = 0.8 and one at x = 0.6 from
  # y = -0.8 to the upper edge; the snake starts heading up the left lane (1.95 m wide), goes over the first
  # wall's end (a gap of 1.2 m), down the middle lane (1.5 m: room for a half turn of 0.75 m around each end)
  # and under the second wall's end. A plan of 6.5 m against 4.0 m straight.
  maze_two_turns:
    map:
      start: {x: -2.1, y: -0.7, yaw: 1.5707963}  # heading +y, tail at y = -1.8 [m, m, rad]
      goal: {x: 1.9, y: -0.9}                    # 1.25 m right of the second wall [m]
      obstacles:
        # x in [-1.05, -0.95], y in [-2.0, 0.8] [m]
        - {shape: box, x: -1.0, y: -0.6, yaw: 0.0, length: 0.1, width: 2.8, height: 0.3}
        # x in [0.55, 0.65], y in [-0.8, 2.0] [m]
        - {shape: box, x: 0.6, y: 0.6, yaw: 0.0, length: 0.1, width: 2.8, height: 0.3}
  # A long wall at x = 0.2 from the lower edge to y = 1.1: its only gap (0.9 m) is at the far end, 2.1 m off
  # the straight line at y = -1.0; a plan of 6.5 m against 3.6 m straight (wall_gap's gap is 0.7 m off its
  # line).
  far_gap:
    map:
      start: {x: -1.8, y: -1.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 1.8, y: -1.0}              # 1.55 m right of the wall [m]
      obstacles:
        # x in [0.15, 0.25], y in [-2.0, 1.1] [m]
        - {shape: box, x: 0.2, y: -0.45, yaw: 0.0, length: 0.1, width: 3.1, height: 0.3}
  # A zig-zag: a wall at x = -0.6 from the lower edge to y = 0.3, one at x = 0.6 from y = -0.3 to the upper
  # edge; the straight line y = 0 crosses both, so the snake weaves over the first end and under the second
  # through a lane 1.1 m wide: a plan of 5.5 m against 4.0 m straight.
  zig_zag:
    map:
      start: {x: -1.8, y: 0.0, yaw: 0.0}  # [m, m, rad]
      goal: {x: 2.2, y: 0.0}              # 1.55 m right of the second wall [m]
      obstacles:
        # x in [-0.65, -0.55], y in [-2.0, 0.3] [m]
        - {shape: box, x: -0.6, y: -0.85, yaw: 0.0, length: 0.1, width: 2.3, height: 0.3}
        # x in [0.55, 0.65], y in [-0.3, 2.0] [m]
        - {shape: box, x: 0.6, y: 0.85, yaw: 0.0, length: 0.1, width: 2.3, height: 0.3}
