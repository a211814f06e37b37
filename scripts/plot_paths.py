#!/usr/bin/env python3
"""Top-down plots of evaluation paths: one panel per paths file (snake_evaluate --paths), the arena, the obstacles
(as plot_layout.py draws them: moving ones red, at their start, their path dashed), every episode's head path
(green: reached the goal, red: not), its start (circle) and its goal (star, with the goal radius).

usage: plot_paths.py --out PNG [--episodes N] [--arena-length 6] [--arena-width 4] FILE[=TITLE] ...
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_layout import draw_obstacle  # noqa: E402


def panel(ax, episodes, title, limit, length, width):
    ax.add_patch(patches.Rectangle((-length / 2, -width / 2), length, width, fill=False, color="0.6"))
    shown = episodes[:limit]
    # The obstacles of the first episode (a map's are the same in every one; a random layout's differ: faint).
    for i, episode in enumerate(shown):
        for o in episode["obstacles"]:
            draw_obstacle(ax, o, alpha=0.8 if i == 0 else 0.15, annotate=i == 0)
    for episode in shown:
        xs = [p[1] for p in episode["path"]]
        ys = [p[2] for p in episode["path"]]
        color = "tab:green" if episode["reached_goal"] else "tab:red"
        ax.plot(xs, ys, color=color, lw=1.2, alpha=0.8)
        ax.plot(xs[0], ys[0], "o", color="black", ms=4)
        gx, gy = episode["goal"]
        ax.plot(gx, gy, "*", color="gold", ms=10, mec="black", mew=0.5)
        ax.add_patch(patches.Circle((gx, gy), episode["goal_radius"], fill=False, color="gold", lw=0.8, alpha=0.6))
    reached = sum(1 for e in episodes if e["reached_goal"])
    ax.set_title(f"{title}: {reached}/{len(episodes)} reached", fontsize=9)
    ax.set_xlim(-length / 2 - 0.2, length / 2 + 0.2)
    ax.set_ylim(-width / 2 - 0.2, width / 2 + 0.2)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="+", help="paths file, optionally =TITLE")
    parser.add_argument("--out", required=True)
    parser.add_argument("--episodes", type=int, default=10, help="episodes drawn per panel")
    parser.add_argument("--arena-length", type=float, default=6.0)
    parser.add_argument("--arena-width", type=float, default=4.0)
    args = parser.parse_args()
    columns = min(3, len(args.files))
    rows = math.ceil(len(args.files) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.0 * rows), squeeze=False)
    for ax in axes.flat[len(args.files):]:
        ax.axis("off")
    for ax, spec in zip(axes.flat, args.files):
        path, _, title = spec.partition("=")
        try:
            with open(path) as handle:
                episodes = yaml.safe_load(handle)["episodes"]
        except (OSError, KeyError, TypeError, yaml.YAMLError) as error:
            print(f"plot_paths.py: {path}: cannot be read as a paths file: {error}", file=sys.stderr)
            return 2
        panel(ax, episodes, title or path, args.episodes, args.arena_length, args.arena_width)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"plot_paths.py: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
