# The camera on the snake's head and the plant that marks the goal (snake_ddqn::CameraConfig). Units in brackets.
enabled: false          # render one frame per action (after it, where the task reads the head's yaw); off:
                        # the paper's task bit for bit
width: 160              # [px]; small: it is rendered once per action during training
height: 120             # [px]
horizontal_fov: 100.0   # [deg], a wide-angle module; square pixels (vertical 83.6 deg at 160 x 120)
near: 0.02              # [m] nearer surfaces read depth -inf (REP 118)
far: 4.0                # [m] farther surfaces are not seen (the 6 x 4 m arena's half diagonal is 3.6 m)
mount:                  # on the head link: x forward, y left, z up from its centre
  x: 0.05               # [m] the head's front face
  y: 0.0                # [m]
  z: 0.0                # [m] on the head's axis, 3 cm above flat ground
  pitch: 0.0            # [deg] tilt of the view, positive down
plant:                  # the goal as the camera sees it; visual only (no collision, not in the range scan)
  radius: 0.06          # [m] of the stem and its round top
  height: 0.3           # [m] ground to the top of the round top
