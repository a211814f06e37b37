# The action space: three compound-serpenoid gaits (Tesch et al. 2009). Joint k of the pitch (or yaw)
# group follows offset + amplitude * sin(2 pi frequency t + k * phase_lag). Angles [rad].
frequency: 0.5         # temporal frequency of every gait [Hz]
action_duration: 2.0   # one action runs its gait this long [s]
transition_time: 0.5   # wave parameters blend from the previous gait over this time [s]
gaits:
  rectilinear:
    pitch: {amplitude: 0.3, offset: 0.0, phase_lag: 1.2566}
    yaw: {amplitude: 0.0, offset: 0.0, phase_lag: 0.0}
  left_serpentine:
    pitch: {amplitude: 0.0, offset: 0.0, phase_lag: 0.0}
    yaw: {amplitude: 0.5, offset: 0.2, phase_lag: 1.2566}
  right_serpentine:
    pitch: {amplitude: 0.0, offset: 0.0, phase_lag: 0.0}
    yaw: {amplitude: 0.5, offset: -0.2, phase_lag: 1.2566}
