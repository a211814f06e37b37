#!/usr/bin/env python3
"""CPU cost of model variants (physics_exploration.md, part 2): physics_lab bench (random gait switches,
the snake reset every 100 actions, thread CPU time) on mud and default, variants interleaved, REPS rounds;
prints the median environment steps (actions) per CPU second and the ratio to the first variant.
usage: speed.py [REPS] [ACTIONS] < variants   (one variant a line: LABEL key=value ...)"""
import os, re, statistics, subprocess, sys

lab = os.environ.get("LAB", ".catkin_ws/devel/lib/snake_ddqn/physics_lab")
reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
actions = sys.argv[2] if len(sys.argv) > 2 else "150"
variants = [l.split() for l in sys.stdin if l.strip() and not l.startswith("#")]
res = {}
for r in range(reps):
    for v in variants:
        for t in ("mud", "default"):
            cmd = [lab, "bench", "--terrain", t, "--actions", actions, "--seed", "7"]
            for s in v[1:]:
                cmd += ["--gaits", s[6:]] if s.startswith("gaits=") else ["--set", s]
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            m = re.search(r"physics_steps_per_s (\S+) env_steps_per_s (\S+)", out)
            res.setdefault((v[0], t), []).append((float(m.group(1)), float(m.group(2))))
base = {t: statistics.median(e for _, e in res[(variants[0][0], t)]) for t in ("mud", "default")}
print(f"{'variant':34s} {'terrain':8s} {'physics steps/s':>16s} {'env steps/s':>12s} {'ratio':>6s}  (median of {reps}; all env values)")
for v in variants:
    for t in ("mud", "default"):
        rows = res[(v[0], t)]
        p = statistics.median(x for x, _ in rows)
        e = statistics.median(y for _, y in rows)
        b = res[(variants[0][0], t)]
        per_round = statistics.median(y / by for (_, y), (_, by) in zip(rows, b))
        print(f"{v[0]:34s} {t:8s} {p:16.0f} {e:12.1f} {e / base[t]:6.2f}  per-round ratio median {per_round:4.2f}  "
              f"{' '.join(f'{y:.0f}' for _, y in rows)}")
