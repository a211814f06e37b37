#!/usr/bin/env python3
"""Fidelity of a physics model against another (default: the 120 Hz model against the previous 240 Hz one).

Measured with gait_tuner on every shipped terrain:
  * speed and turning rate of every gait over 10 and 30 actions, from three start headings (0, +120, -120 deg),
    after one warm-up action; speed = net speed along the start heading for rectilinear, path speed for the
    serpentines (they circle); changes over 15 % are marked **;
  * servo tracking error (rms) and joint torque (rms, peak, share of motor-steps at the torque limit) per gait;
  * 30 simulated minutes of random gait switches per terrain: blow-ups, and whether a repeat of the same inputs
    ends in the bit-identical state (a hash of every link pose at each reset and at the end).
Writes Markdown to stdout (and to --out). Both cores are used (one gait_tuner per core).

usage: scripts/model_fidelity.py [--base box_240hz] [--model box_120hz] [--soak-actions 1800] [--out FILE]
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TUNER = os.path.join(REPO, ".catkin_ws", "devel", "lib", "snake_ddqn", "gait_tuner")
STARTS_DEG = (0, 120, -120)
ACTION_COUNTS = (10, 30)
GAITS = ("rectilinear", "left_serpentine", "right_serpentine")


def tuner(model, *args):
    out = subprocess.run([TUNER, "--model", model, *args], check=True, capture_output=True, text=True).stdout
    return out.splitlines()


def table_rows(model, yaw_deg, actions):
    """gait_tuner's table: {(terrain, gait): {column: value}}."""
    rows = {}
    for line in tuner(model, "--actions", str(actions), "--yaw", repr(yaw_deg * 3.141592653589793 / 180)):
        parts = [p.split() for p in line.split("|")]
        if len(parts) != 4 or len(parts[0]) != 6 or parts[0][1] not in GAITS or parts[0][2] == "fwd[m/s]":
            continue
        # terrain gait fwd path turn lat | per action ... | track sink roll | torque rms, peak, at limit [BLOWN UP]
        fwd, path, turn = (float(x) for x in parts[0][2:5])
        rows[(parts[0][0], parts[0][1])] = dict(fwd=fwd, path=path, turn=turn, track=float(parts[2][0]),
                                                torque_rms=float(parts[3][0]), torque_peak=float(parts[3][1]),
                                                at_limit=float(parts[3][2]), blown_up=len(parts[3]) > 3)
    return rows


def soak(model, actions):
    """{terrain: (blow-ups, state hash)} of `actions` random gait switches per terrain."""
    result = {}
    for line in tuner(model, "--bench", str(actions)):
        if line.startswith("bench ") and "state hash" in line:
            cells = line.split()
            result[cells[1]] = (int(line.split(": ")[1].split()[0]), cells[-1])
    return result


def mean(values):
    return sum(values) / len(values)


def speed(row, gait):
    return row["fwd"] if gait == "rectilinear" else row["path"]


def change(new, old):
    if abs(old) < 1e-9:
        return ""
    pct = 100.0 * (new - old) / abs(old)
    return " (%s%+.0f%%%s)" % ("**" if abs(pct) > 15 else "", pct, "**" if abs(pct) > 15 else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", default="box_240hz", help="the model compared against (the previous one)")
    parser.add_argument("--model", default="box_120hz", help="the model measured (the default one)")
    parser.add_argument("--soak-actions", type=int, default=1800, help="random actions per terrain (1 s each)")
    parser.add_argument("--out", help="also write the Markdown here")
    args = parser.parse_args()
    if not os.access(TUNER, os.X_OK):
        sys.exit("model_fidelity.py: %s is missing: run scripts/setup.sh first" % TUNER)
    models = (args.base, args.model)

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        tables = {(m, y, a): pool.submit(table_rows, m, y, a) for m in models for y in STARTS_DEG for a in ACTION_COUNTS}
        soaks = {(m, r): pool.submit(soak, m, args.soak_actions) for m in models for r in (0, 1)}
        tables = {k: f.result() for k, f in tables.items()}
        soaks = {k: f.result() for k, f in soaks.items()}

    keys = sorted(tables[(args.base, 0, 10)].keys())
    lines = ["# Physics model fidelity: `%s` against `%s`" % (args.model, args.base), "",
             "Made by `scripts/model_fidelity.py --base %s --model %s --soak-actions %d` (gait_tuner, every shipped "
             "terrain, start headings %s deg, one warm-up action)." % (args.base, args.model, args.soak_actions,
                                                                         ", ".join("%+d" % y for y in STARTS_DEG)),
             "Speed [m/s]: net along the start heading for rectilinear, along the path for the serpentines. Turning "
             "[deg/s]. Mean of the starts; %% = change of `%s` against `%s` (of the size of the turning rate), ** over 15 %%." % (args.model, args.base),
             ""]
    for actions in ACTION_COUNTS:
        lines += ["## %d actions" % actions, "",
                  "| terrain | gait | speed %s | speed %s | turn %s | turn %s |" % (args.base, args.model, args.base,
                                                                                 args.model),
                  "|---|---|---:|---:|---:|---:|"]
        for terrain, gait in keys:
            def avg(model, column):
                return mean([(speed(tables[(model, y, actions)][(terrain, gait)], gait) if column == "speed"
                              else tables[(model, y, actions)][(terrain, gait)][column]) for y in STARTS_DEG])
            s0, s1 = avg(args.base, "speed"), avg(args.model, "speed")
            t0, t1 = avg(args.base, "turn"), avg(args.model, "turn")
            turn_change = change(abs(t1), abs(t0)) if gait != "rectilinear" else ""  # of the turning rate's size
            lines.append("| %s | %s | %.3f | %.3f%s | %+.1f | %+.1f%s |" % (terrain, gait, s0, s1, change(s1, s0), t0,
                                                                           t1, turn_change))
        lines.append("")
    lines += ["## Servos (30 actions, mean over terrains and starts; peak = the largest of any joint and step)", "",
              "| gait | tracking rms [rad] %s | %s | torque rms [N m] %s | %s | peak torque [N m] %s | %s | "
              "motor-steps at the limit %s | %s |" % ((args.base, args.model) * 4),
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for gait in GAITS:
        cells = []
        for column, fmt in (("track", "%.3f"), ("torque_rms", "%.2f"), ("torque_peak", "%.2f"), ("at_limit", "%.1f %%")):
            for model in models:
                values = [tables[(model, y, 30)][k][column] for y in STARTS_DEG for k in keys if k[1] == gait]
                cells.append(fmt % (max(values) if column == "torque_peak" else mean(values)))
        lines.append("| %s | %s |" % (gait, " | ".join(cells)))
    lines += ["", "## Random gait switches, %d s simulated per terrain (a new start every 40 actions)" % args.soak_actions,
              "", "| terrain | blow-ups %s | blow-ups %s | repeat bit-identical %s | %s |" % ((args.base, args.model) * 2),
              "|---|---:|---:|---|---|"]
    for terrain in sorted(soaks[(args.model, 0)]):
        same = ["yes" if soaks[(m, 0)][terrain][1] == soaks[(m, 1)][terrain][1] else "**no**" for m in models]
        lines.append("| %s | %d | %d | %s | %s |" % (terrain, soaks[(args.base, 0)][terrain][0],
                                                    soaks[(args.model, 0)][terrain][0], same[0], same[1]))
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
