#!/usr/bin/env python3
"""The table and heat maps of a terrain sweep (terrain_sweep's sweep.csv).

  plot_sweep.py --csv DIR/sweep.csv [--terrains config/terrains.yaml] [--policy checkpoint] [--baseline heuristic]
                [--training-ranges config/randomised.yaml] [--out DIR]

Writes, next to the CSV unless --out says otherwise:
  sweep.md           per cell: the axes' values, each policy's success rate and mean steps, and the policy's
                     success (points) and mean steps (ratio) relative to the baseline;
  sweep_success.png  success rate of the policy minus the baseline's [percentage points], per cell;
  sweep_steps.png    mean steps per episode of the policy over the baseline's (truncated episodes count 100).
The first axis runs along x, the second along y, one panel per value of the others; the paper's five terrains
(from --terrains) are marked where they fall on the grid (on the panel nearest to their other parameters).
With --training-ranges (a file with terrain_randomisation: ranges:, the policy's training terrains), cells outside
the ranges are held out: hatched on the maps and marked in the table. Ends with the issue's targets per cell
(where the baseline reaches at least 98%: the policy at least 98%, mean steps at most 1.1 times the baseline's)
as lines "RESULT <name> <value>".
Run it with Debian's /usr/bin/python3 (matplotlib, PyYAML).
"""
import argparse
import csv
import itertools
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

FIXED_COLUMNS = ("policy", "episodes", "successes", "failures", "efficiency", "mean_reward", "mean_steps",
                 "mean_success_steps")


def read(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        if "cell" not in header or "policy" not in header:
            sys.exit(f"plot_sweep.py: {path}: not a sweep.csv (expected columns cell, <axes>, policy, ...)")
        axes = header[1:header.index("policy")]
        if not axes:
            sys.exit(f"plot_sweep.py: {path}: no axis columns between 'cell' and 'policy'")
        rows = list(reader)
    cells = {}
    for row in rows:
        cell = cells.setdefault(int(row["cell"]), {"values": tuple(float(row[a]) for a in axes), "policies": {}})
        cell["policies"][row["policy"]] = {k: float(row[k]) for k in FIXED_COLUMNS[1:]}
    return axes, cells


def relative(cell, policy, baseline):
    p, b = cell["policies"].get(policy), cell["policies"].get(baseline)
    if p is None or b is None:
        return math.nan, math.nan
    success = 100.0 * (p["efficiency"] - b["efficiency"])
    steps = p["mean_steps"] / b["mean_steps"] if b["mean_steps"] > 0 else math.nan
    return success, steps


def training_ranges(path):
    """{parameter: (min, max)} of a terrain randomisation file (an override file of the run config)."""
    if not path:
        return {}
    with open(path) as f:
        ranges = ((yaml.safe_load(f) or {}).get("terrain_randomisation") or {}).get("ranges") or {}
    if not ranges:
        sys.exit(f"plot_sweep.py: {path}: no terrain_randomisation: ranges:")
    return {name: (float(lo), float(hi)) for name, (lo, hi) in ranges.items()}


def held_out(axes, values, ranges):
    """True when a cell lies outside the training ranges of any of its axes."""
    return any(a in ranges and not ranges[a][0] <= v <= ranges[a][1] for a, v in zip(axes, values))


def targets(axes, cells, policy, baseline, ranges):
    """The issue's targets over the cells where the baseline reaches at least 98%."""
    eligible = [c for c in cells.values() if baseline in c["policies"] and policy in c["policies"]
                and c["policies"][baseline]["efficiency"] >= 0.98]
    result = {"cells_baseline_at_least_98": len(eligible)}
    for label, group in (("", eligible), ("held_out_", [c for c in eligible if held_out(axes, c["values"], ranges)])):
        if label and not ranges:
            continue
        result[f"{label}cells"] = len(group)
        result[f"{label}cells_success_at_least_98"] = sum(c["policies"][policy]["efficiency"] >= 0.98 for c in group)
        ratios = [relative(c, policy, baseline)[1] for c in group]
        result[f"{label}cells_steps_at_most_1.1"] = sum(r <= 1.1 for r in ratios)
        result[f"{label}worst_steps_ratio"] = round(max(ratios), 3) if ratios else math.nan
        result[f"{label}worst_success"] = min(c["policies"][policy]["efficiency"] for c in group) if group else math.nan
    return result


def table(axes, cells, policy, baseline, ranges):
    policies = sorted({name for c in cells.values() for name in c["policies"]},
                      key=lambda n: (n != policy, n != baseline, n))
    head = axes + [f"{p} success" for p in policies] + [f"{p} mean steps" for p in policies] + [
        f"{policy} - {baseline} success [points]", f"{policy} / {baseline} mean steps"] + (
        ["held out"] if ranges else [])
    lines = ["| " + " | ".join(head) + " |", "|" + "---:|" * len(head)]
    for index in sorted(cells):
        c = cells[index]
        success, steps = relative(c, policy, baseline)
        cols = [f"{v:g}" for v in c["values"]]
        cols += [f"{100 * c['policies'][p]['efficiency']:.0f}%" if p in c["policies"] else "" for p in policies]
        cols += [f"{c['policies'][p]['mean_steps']:.1f}" if p in c["policies"] else "" for p in policies]
        flag = lambda text, bad: f"**{text}**" if bad else text  # noqa: E731
        cols += [flag(f"{success:+.0f}", success < -2), flag(f"{steps:.2f}", steps > 1.1)]
        if ranges:
            cols.append("yes" if held_out(axes, c["values"], ranges) else "")
        lines.append("| " + " | ".join(cols) + " |")
    return "\n".join(lines) + "\n"


def paper_terrains(path, axes):
    if not path or not Path(path).is_file():
        return {}
    with open(path) as f:
        terrains = (yaml.safe_load(f) or {}).get("terrains", {})
    return {name: tuple(float(t.get(a, math.nan)) for a in axes) for name, t in terrains.items()}


def heat_maps(axes, cells, policy, baseline, marks, metric, out, ranges):
    xs = sorted({c["values"][0] for c in cells.values()})
    ys = sorted({c["values"][1] for c in cells.values()}) if len(axes) > 1 else [None]
    rest = [sorted({c["values"][i] for c in cells.values()}) for i in range(2, len(axes))]
    panels = list(itertools.product(*rest)) if rest else [()]
    by_values = {c["values"]: c for c in cells.values()}
    fig, axs = plt.subplots(1, len(panels), figsize=(4.6 * len(panels) + 1.2, 4.2), squeeze=False)
    if metric == "success":
        title, cmap, vmin, vmax = f"success: {policy} - {baseline} [points]", "RdYlGn", -50, 50
    else:
        title, cmap, vmin, vmax = f"mean steps: {policy} / {baseline}", "RdYlGn_r", 0.5, 1.5
    image = None
    for ax, panel in zip(axs[0], panels):
        grid = []
        for y in ys:
            row = []
            for x in xs:
                values = (x,) + ((y,) if y is not None else ()) + panel
                cell = by_values.get(values)
                success, steps = relative(cell, policy, baseline) if cell else (math.nan, math.nan)
                value = success if metric == "success" else steps
                row.append(value)
                if not math.isnan(value):
                    ax.text(xs.index(x), ys.index(y), f"{value:+.0f}" if metric == "success" else f"{value:.2f}",
                            ha="center", va="center", fontsize=8)
                if cell and held_out(axes, values, ranges):
                    ax.add_patch(plt.Rectangle((xs.index(x) - 0.5, (ys.index(y) if y is not None else 0) - 0.5),
                                               1, 1, fill=False, hatch="//", edgecolor="grey", linewidth=0))
            grid.append(row)
        image = ax.imshow(grid, origin="lower", cmap=cmap, vmin=vmin, vmax=vmax, aspect="auto")
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
        ax.set_xlabel(axes[0])
        if len(axes) > 1:
            ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
            ax.set_ylabel(axes[1])
        else:
            ax.set_yticks([])
        ax.set_title(", ".join(f"{a} {v:g}" for a, v in zip(axes[2:], panel)) or title, fontsize=9)
        # The paper's terrains on the panel nearest to their other parameters, placed by interpolation.
        for name, values in marks.items():
            if any(math.isnan(v) for v in values[:2]) or rest and min(
                    panels, key=lambda p: sum(abs(a - b) for a, b in zip(p, values[2:]))) != panel:
                continue
            px = interpolate(xs, values[0])
            py = interpolate(ys, values[1]) if len(axes) > 1 else 0.0
            if px is not None and py is not None:
                ax.plot(px, py, marker="o", markerfacecolor="none", markeredgecolor="black", markersize=12)
                ax.annotate(name, (px, py), textcoords="offset points", xytext=(0, 9), ha="center", fontsize=8)
    fig.suptitle(title + ("  (hatched: held out, outside the training ranges)" if ranges else ""))
    fig.subplots_adjust(wspace=0.35)  # room for each panel's y label
    fig.colorbar(image, ax=axs[0].tolist(), shrink=0.85)
    fig.savefig(out, dpi=110)
    plt.close(fig)


def interpolate(ticks, value):
    """Position of `value` on an axis whose ticks are `ticks` at 0, 1, 2, ... (None when off the grid)."""
    if ticks == [None]:
        return 0.0
    if value < ticks[0] or value > ticks[-1]:
        return None
    for i in range(len(ticks) - 1):
        if ticks[i] <= value <= ticks[i + 1]:
            return i + (value - ticks[i]) / (ticks[i + 1] - ticks[i])
    return float(len(ticks) - 1)


def main():
    parser = argparse.ArgumentParser(description="Table and heat maps of a terrain sweep")
    parser.add_argument("--csv", required=True, help="sweep.csv of terrain_sweep")
    parser.add_argument("--terrains", help="terrains file whose terrains are marked on the grid")
    parser.add_argument("--policy", default="checkpoint")
    parser.add_argument("--baseline", default="heuristic")
    parser.add_argument("--training-ranges", help="the policy's terrain randomisation file: cells outside are held out")
    parser.add_argument("--out", help="output directory (default: the CSV's)")
    args = parser.parse_args()
    axes, cells = read(args.csv)
    out = Path(args.out or Path(args.csv).parent)
    out.mkdir(parents=True, exist_ok=True)
    names = {n for c in cells.values() for n in c["policies"]}
    for needed in (args.policy, args.baseline):
        if needed not in names:
            sys.exit(f"plot_sweep.py: {args.csv}: no policy '{needed}' (it has {', '.join(sorted(names))})")
    ranges = training_ranges(args.training_ranges)
    text = table(axes, cells, args.policy, args.baseline, ranges)
    summary = targets(axes, cells, args.policy, args.baseline, ranges)
    text += "\n" + "".join(f"RESULT {k} {v}\n" for k, v in summary.items())
    (out / "sweep.md").write_text(text)
    marks = paper_terrains(args.terrains, axes)
    heat_maps(axes, cells, args.policy, args.baseline, marks, "success", out / "sweep_success.png", ranges)
    heat_maps(axes, cells, args.policy, args.baseline, marks, "steps", out / "sweep_steps.png", ranges)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
