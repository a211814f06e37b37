# The faults of robot_sim_faults.test: motion capture 100 ms late, and its stream stopping 4 s (simulated)
# into each episode.
pose_latency: 0.1       # [s]
pose_stops_after: 4.0   # [s]
