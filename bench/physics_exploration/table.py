#!/usr/bin/env python3
"""Fidelity of a model variant (physics_exploration.md, part 2): speed (net head displacement / time) and
turning rate (unwrapped head yaw change / time) of each gait on each terrain, from reset, over 10 and 30
actions, from 3 start headings (0, +120, -120 deg), plus servo tracking rms and peak motor torque.
usage: table.py LABEL [key=value ...]   -> raw/LABEL.txt;   table.py --compare BASE LABEL... -> markdown"""
import os, statistics, subprocess, sys
from collections import defaultdict

lab = os.environ.get("LAB", ".catkin_ws/devel/lib/snake_ddqn/physics_lab")
raw = os.path.join(os.path.dirname(os.path.abspath(__file__)), "raw")
os.makedirs(raw, exist_ok=True)


def run(label, sets):
    lines = []
    for n in (10, 30):
        cmd = [lab, "table", "--terrain", "all", "--actions", str(n), "--yaws", "0,2.0944,-2.0944"]
        if os.environ.get("GAITS_FILE"):  # a re-tuned gaits.yaml
            cmd += ["--gaits", os.environ["GAITS_FILE"]]
        for s in sets:
            cmd += ["--set", s]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        lines += [f"N {n} {l}" for l in out.splitlines()]
    with open(os.path.join(raw, label + ".txt"), "w") as f:
        f.write("# physics_lab table --terrain all --yaws 0,2.0944,-2.0944 --actions 10|30 " +
                (f"--gaits {os.environ['GAITS_FILE']} " if os.environ.get("GAITS_FILE") else "") +
                " ".join("--set " + s for s in sets) + "\n" + "\n".join(lines) + "\n")


def load(label):
    d = defaultdict(list)
    for l in open(os.path.join(raw, label + ".txt")):
        if l.startswith("#"):
            continue
        w = l.split()
        n, terrain, gait = int(w[1]), w[2], w[3]
        kv = dict(zip(w[5::2], map(float, w[6::2])))
        d[(n, terrain, gait)].append(kv)
    return d


def compare(base, labels):
    B = load(base)
    Ls = {l: load(l) for l in labels}
    for n in (10, 30):
        print(f"\n{n} actions (mean of 3 starts; speed [m/s]: net for rectilinear, along the path for the serpentines;"
              f" turn [deg/s]; % = change against {base}, ** over 15%)\n")
        print(f"| terrain | gait | {base} speed | {base} turn |" + "".join(f" {l} speed | {l} turn |" for l in labels))
        print("|---|---|---:|---:|" + "---:|---:|" * len(labels))
        for key in sorted(k for k in B if k[0] == n):
            sk = "speed" if key[2] == "rectilinear" else "path"
            bs = statistics.mean(r[sk] for r in B[key])
            bt = statistics.mean(r["turn"] for r in B[key])
            row = f"| {key[1]} | {key[2]} | {bs:.3f} | {bt:+.1f} |"
            for l in labels:
                rs = Ls[l][key]
                s = statistics.mean(r[sk] for r in rs)
                t = statistics.mean(r["turn"] for r in rs)
                ds = 100 * (s - bs) / bs
                flag = lambda x: "**" if abs(x) > 15 else ""
                dt = 100 * (t - bt) / bt
                row += f" {s:.3f} ({flag(ds)}{ds:+.0f}%{flag(ds)}) | {t:+.1f}"
                row += " |" if key[2] == "rectilinear" else f" ({flag(dt)}{dt:+.0f}%{flag(dt)}) |"
            print(row)
    print("\nservo tracking rms [rad] / rms motor torque [N m] / share of motor-steps at the 2.5 N m limit / contact points per step / blow-ups"
          " (30 actions, mean over terrains and starts)\n")
    print("| gait | " + " | ".join([base] + labels) + " |")
    print("|---|" + "---|" * (1 + len(labels)))
    for g in ("rectilinear", "left_serpentine", "right_serpentine"):
        row = f"| {g} |"
        for D in [B] + [Ls[l] for l in labels]:
            rs = [r for k, v in D.items() if k[0] == 30 and k[2] == g for r in v]
            row += (f" {statistics.mean(r['track'] for r in rs):.3f} / {statistics.mean(r['torque_rms'] for r in rs):.2f} / "
                    f"{statistics.mean(r['saturated'] for r in rs):.2f} / "
                    f"{statistics.mean(r['contacts'] for r in rs):.1f} / {int(sum(r['blown'] for r in rs))} |")
        print(row)


if sys.argv[1] == "--compare":
    compare(sys.argv[2], sys.argv[3:])
else:
    run(sys.argv[1], sys.argv[2:])
