#!/usr/bin/env python3
"""Draws the fixed maps of an obstacle layouts file (config/obstacles.yaml) top-down: the arena, every
obstacle where it stands at time 0 (a moving one also with its path, dashed, and an arrow the way it starts),
the snake's start (the head as a dot, the body as a line behind it) and the goal with its radius.

  plot_layout.py [--layouts FILE] [--task FILE] [--body 1.1] [-o layouts.png] [NAME ...]

NAMEs: the maps to draw (default: every map of the file), one panel each. Random layouts are drawn from each
episode's seed by the task (snake_ddqn::drawLayout), so they have no picture here. The arena and the goal
radius come from --task (config/task.yaml); --body is the snake's length [m]. Needs matplotlib and PyYAML.
"""
import argparse
import math
import os
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG = os.path.join(HERE, "..", "config")
# snake_ddqn::Obstacle's defaults: absent keys keep them.
OBSTACLE_DEFAULTS = {"shape": "box", "x": 0.0, "y": 0.0, "yaw": 0.0, "length": 0.2, "width": 0.2, "radius": 0.1,
                     "height": 0.3, "motion": "static", "to_x": 0.0, "to_y": 0.0, "centre_x": 0.0, "centre_y": 0.0,
                     "speed": 0.0}


def box_corners(o):
    """The corners of a box's footprint, counter-clockwise."""
    c, s = math.cos(o["yaw"]), math.sin(o["yaw"])
    hl, hw = 0.5 * o["length"], 0.5 * o["width"]
    return [(o["x"] + c * dl - s * dw, o["y"] + s * dl + c * dw)
            for dl, dw in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw))]


def draw_obstacle(ax, entry, alpha=1.0, annotate=True):
    """One obstacle where it stands at time 0; a moving one (red) also with its path, dashed, and, when
    `annotate`, an arrow the way it starts and its speed. Used by plot_paths.py too."""
    from matplotlib import patches

    o = dict(OBSTACLE_DEFAULTS, **entry)
    moving = o["motion"] != "static"
    colour = "tab:red" if moving else "0.35"
    if o["shape"] == "cylinder":
        ax.add_patch(patches.Circle((o["x"], o["y"]), o["radius"], color=colour, alpha=alpha))
    else:
        ax.add_patch(patches.Polygon(box_corners(o), closed=True, color=colour, alpha=alpha))
    if not annotate:
        return
    if o["motion"] == "segment":
        ax.plot([o["x"], o["to_x"]], [o["y"], o["to_y"]], ls="--", lw=1, color=colour)
        dx, dy = o["to_x"] - o["x"], o["to_y"] - o["y"]
    elif o["motion"] == "circle":
        r = math.hypot(o["x"] - o["centre_x"], o["y"] - o["centre_y"])
        ax.add_patch(patches.Circle((o["centre_x"], o["centre_y"]), r, fill=False, ls="--", lw=1, ec=colour))
        dx, dy = -(o["y"] - o["centre_y"]), o["x"] - o["centre_x"]  # counter-clockwise
    if moving and math.hypot(dx, dy) > 0:
        scale = 0.4 / math.hypot(dx, dy)
        ax.annotate("", xy=(o["x"] + dx * scale, o["y"] + dy * scale), xytext=(o["x"], o["y"]),
                    arrowprops={"arrowstyle": "->", "color": colour})
        ax.text(o["x"], o["y"] - 0.3, "%.2g m/s" % o["speed"], ha="center", va="top", fontsize=7, color=colour)


def draw_map(ax, name, layout, task, body):
    from matplotlib import patches

    half_x, half_y = 0.5 * task["arena_length"], 0.5 * task["arena_width"]
    ax.add_patch(patches.Rectangle((-half_x, -half_y), 2 * half_x, 2 * half_y, fill=False, lw=1.5, ec="0.3"))
    for entry in layout.get("obstacles") or []:
        draw_obstacle(ax, entry)
    start, goal = layout["start"], layout["goal"]
    yaw = start.get("yaw", 0.0)
    ax.plot([start["x"], start["x"] - body * math.cos(yaw)], [start["y"], start["y"] - body * math.sin(yaw)],
            lw=4, color="tab:green", solid_capstyle="round")
    ax.plot(start["x"], start["y"], "o", color="darkgreen", label="start (head)")
    ax.plot(goal["x"], goal["y"], "*", ms=12, color="tab:blue", label="goal")
    ax.add_patch(patches.Circle((goal["x"], goal["y"]), task["goal_radius"], fill=False, ls=":", ec="tab:blue"))
    ax.set_xlim(-half_x - 0.1, half_x + 0.1)
    ax.set_ylim(-half_y - 0.1, half_y + 0.1)
    ax.set_aspect("equal")
    ax.set_title(name)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", default=os.path.join(CONFIG, "obstacles.yaml"))
    parser.add_argument("--task", default=os.path.join(CONFIG, "task.yaml"))
    parser.add_argument("--body", type=float, default=1.1, help="the snake's length [m]")
    parser.add_argument("-o", "--output", default="layouts.png")
    parser.add_argument("names", nargs="*")
    args = parser.parse_args()
    with open(args.layouts) as f:
        layouts = yaml.safe_load(f)["layouts"]
    with open(args.task) as f:
        task = dict({"arena_length": 6.0, "arena_width": 4.0, "goal_radius": 1.0}, **(yaml.safe_load(f) or {}))
    maps = [name for name, entry in layouts.items() if "map" in entry]
    names = args.names or maps
    for name in names:
        if name not in maps:
            sys.exit("plot_layout.py: '%s' is not a map of %s: expected one of %s" % (name, args.layouts,
                                                                                   ", ".join(maps)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = min(2, len(names))
    rows = (len(names) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(6 * columns, 4.3 * rows), squeeze=False)
    for ax, name in zip(axes.flat, names):
        draw_map(ax, name, layouts[name]["map"], task, args.body)
    for ax in list(axes.flat)[len(names):]:
        ax.set_visible(False)
    axes.flat[0].legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(args.output)


if __name__ == "__main__":
    main()
