# The action space: three compound-serpenoid gaits (Tesch et al. 2009). Joint k of the pitch (or yaw)
# group (k = 0 next to the head) follows offset + amplitude * sin(2 pi frequency t + k * phase_lag).
# Angles [rad]. Joints alternate pitch, yaw, pitch, ... so successive joints of a group are 2 links
# (0.2 m) apart. Signs: a positive yaw angle bends the body to the left (head side counter-clockwise);
# phase_lag > 0 makes the wave travel from the tail to the head, < 0 from the head to the tail.
# Values tuned with gait_tuner (src/tools/gait_tuner.cpp) on all five terrains of terrains.yaml, for the
# default physics model (120 Hz). Measured from the origin, 1 warm-up action then 10 actions of each gait
# (`rosrun snake_ddqn gait_tuner --actions 10`):
#   terrain    rectilinear        left_serpentine       right_serpentine
#              [m/s]  [deg/s]     [deg/s]  path [m/s]   [deg/s]  path [m/s]
#   concrete   0.24   -0.1        +30.1    0.37         -29.2    0.35
#   default    0.25   +0.8        +42.5    0.54         -42.3    0.54
#   metallic   0.23   -0.2        +33.3    0.44         -33.5    0.45
#   mud        0.16   +1.5        +19.4    0.28         -19.5    0.28
#   wooden     0.26   -0.1        +34.1    0.45         -31.8    0.43
# i.e. a half turn takes 4-9 actions; a heading policy (turn while |beta| > 20 deg, else rectilinear)
# reaches 49-50 of 50 goals of the paper's task on every terrain in 9-15 actions on average
# (gait_tuner --policy 50).
frequency: 1.0         # temporal frequency of every gait [Hz]; one action = one full period
action_duration: 1.0   # one action runs its gait this long [s]; a whole number of periods, so the head
                       # yaw (which swings with the wave) is read at the same phase after every action
transition_time: 0.5   # wave parameters blend from the previous gait over this time [s]
gaits:
  # Vertical travelling wave (caterpillar-like rectilinear motion): one wave on the 5 pitch joints
  # (phase_lag 2 pi / 5), travelling tail to head, which carries the body forward. 0.9 rad is about the
  # most the 2.5 N m servos lift at 1 Hz (1.0 rad: 0.09 rad rms tracking error); stiffer servos (3-5 N m)
  # with waves of 1-1.15 rad rolled the snake over on smooth floors, and phase lags of 1.0 or 1.5 were
  # slower. No yaw wave; its phase lag equals the serpentines' so switching only blends amplitudes and
  # offsets.
  rectilinear:
    pitch: {amplitude: 0.9, offset: 0.0, phase_lag: 1.2566}
    yaw: {amplitude: 0.0, offset: 0.0, phase_lag: -0.8}
  # Lateral undulation with a constant bend: 0.6 rad, a wave about 1.6 m long (longer than the 1.1 m
  # body, phase_lag -0.8), travelling head to tail. The offset curves the path: +0.22 rad turns left
  # (counter-clockwise, yaw grows); 0.25 with the 240 Hz model (config/models/box_240hz.yaml), lowered
  # for 120 Hz, where the serpentines turn faster on the high-friction floors. Shorter waves (phase_lag -1.26 .. -2) turned erratically or not at all
  # at the higher along-body friction of mud.
  # right_serpentine is the exact mirror image: amplitude and offset negated (a negative amplitude is the
  # wave shifted by half a period). With +0.6 / -0.22 instead, the head would end every action swung
  # ~65 deg to the right of the body's heading (left: ~5 deg), so the yaw the agent sees after a right
  # turn would be off by 60 deg more than after a left turn.
  left_serpentine:
    pitch: {amplitude: 0.0, offset: 0.0, phase_lag: 1.2566}
    yaw: {amplitude: 0.6, offset: 0.22, phase_lag: -0.8}
  right_serpentine:
    pitch: {amplitude: 0.0, offset: 0.0, phase_lag: 1.2566}
    yaw: {amplitude: -0.6, offset: -0.22, phase_lag: -0.8}
