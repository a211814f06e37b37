#!/usr/bin/env python3
"""Frictionless drift of each gait (physics_exploration.md, part 1): head and COM displacement between the
ends of action 10 and action 40 on bench/terrains_frictionless.yaml, with physics_lab --set overrides.
usage: drift.py LABEL [key=value ...]   (env LAB = path of physics_lab; GAITS = comma list)"""
import json, math, os, subprocess, sys

lab = os.environ.get("LAB", ".catkin_ws/devel/lib/snake_ddqn/physics_lab")
gaits = os.environ.get("GAITS", "rectilinear,left_serpentine,right_serpentine").split(",")
label, sets = sys.argv[1], sys.argv[2:]
for g in gaits:
    cmd = [lab, "run", "--terrain", "default", "--gait", g, "--actions", "40",
           "--terrains", "bench/terrains_frictionless.yaml"]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.splitlines()
    rows = [json.loads(l) for l in out]
    a, b, s = rows[9], rows[39], rows[-1]
    head = 100 * math.hypot(b["x"] - a["x"], b["y"] - a["y"]) / 30
    com = 100 * math.hypot(b["com_x"] - a["com_x"], b["com_y"] - a["com_y"]) / 30
    vcom = 100 * math.hypot(b["vcom_x"], b["vcom_y"])
    resid = 100 * math.hypot(b["resid_x"] - a["resid_x"], b["resid_y"] - a["resid_y"]) / 30
    dyaw = b["yaw_unwrapped_deg"] - a["yaw_unwrapped_deg"]
    print(f"{label:28s} {g:17s} head {head:6.3f} cm/s  com {com:6.3f} cm/s  (pos-integration part {resid:5.3f})  "
          f"|v_com|@40 {vcom:5.2f} cm/s  dyaw {dyaw:7.1f} deg  blown {s['blown']}")
