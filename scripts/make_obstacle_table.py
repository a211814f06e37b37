#!/usr/bin/env python3
"""The obstacle task's table: success, success without contact, collision steps and steps per episode of the
learned policy (mean and spread over the seeds) and of the baselines, per row (a layout on a terrain, or a named
map). Without contact: the share of episodes that reached the goal with no step in contact with an obstacle (from
the episodes CSV beside each summary): the snake slides around convex obstacles, so a policy that ignores them
still reaches the goal often, but not without touching them. With the planner on (the <terrain>_navigation.csv
beside each summary), also the searches, fallback actions (no plan nor grid path: the local goal was the goal
itself), recoveries and grid path actions (no plan: the local goal was on the grid path) per episode; empty
without it (grid path actions also in files written before they were counted).

usage: make_obstacle_table.py --results RESULTS_DIR --terrain TRAIN_TERRAIN --layouts "random_static ..."
                              --maps "wall_gap ..." [--map-terrains "mud default"]
                              [--out-md obstacles.md] [--out-csv obstacles.csv]

RESULTS_DIR/seed_<S>/eval/<layout>/checkpoint/<terrain>_summary.csv and
RESULTS_DIR/baselines/eval/<layout>/<policy>/<terrain>_summary.csv, as scripts/run.sh --task obstacles writes
them (and the <terrain>_episodes.csv beside each): every layout of --layouts on every terrain, every map of --maps
on each terrain of --map-terrains (default: --terrain). A row a seed or a baseline lacks is an error (exit 1), never averaged over fewer runs.
"""
import argparse
import csv
import statistics
import sys
from pathlib import Path

TERRAINS = ["concrete", "default", "metallic", "mud", "wooden"]
POLICY_ORDER = ["checkpoint", "heuristic", "avoider"]


def read_summary(path):
    with path.open(newline="") as handle:
        return next(csv.DictReader(handle))


def episodes_path(summary_path):
    """The <terrain>_episodes.csv beside a <terrain>_summary.csv."""
    return summary_path.with_name(summary_path.name.replace("_summary.csv", "_episodes.csv"))


def contact_free_share(summary_path):
    """The share of the episodes of <terrain>_episodes.csv beside the summary that reached the goal without a
    collision step."""
    with episodes_path(summary_path).open(newline="") as handle:
        episodes = list(csv.DictReader(handle))
    clean = sum(1 for e in episodes if e["reached_goal"] == "1" and int(e["collision_steps"]) == 0)
    return clean / len(episodes) if episodes else 0.0


NAVIGATION_COUNTS = ["plans", "fallback_actions", "recoveries", "grid_path_actions"]


def navigation_means(summary_path):
    """Per-episode means of NAVIGATION_COUNTS from the <terrain>_navigation.csv beside the summary (None for a
    count the file lacks), or None when the evaluation ran without the planner (no such file)."""
    path = summary_path.with_name(summary_path.name.replace("_summary.csv", "_navigation.csv"))
    if not path.exists():
        return None
    with path.open(newline="") as handle:
        episodes = list(csv.DictReader(handle))
    return {key: (statistics.mean(float(e[key]) for e in episodes) if episodes else 0.0)
            if not episodes or key in episodes[0] else None for key in NAVIGATION_COUNTS}


def spread(values):
    if len(values) < 2:
        return ""
    return f"{min(values):.0%}..{max(values):.0%}, std {100 * statistics.pstdev(values):.1f} pts"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--terrain", required=True)
    parser.add_argument("--layouts", default="")
    parser.add_argument("--maps", default="")
    parser.add_argument("--map-terrains", default=None)
    parser.add_argument("--out-md", type=Path)
    parser.add_argument("--out-csv", type=Path)
    args = parser.parse_args()
    rows = [(layout, terrain) for layout in args.layouts.split() for terrain in TERRAINS]
    map_terrains = (args.map_terrains or args.terrain).split()
    rows += [(layout, terrain) for layout in args.maps.split() for terrain in map_terrains]
    seeds = sorted((p.name.split("_", 1)[1] for p in args.results.glob("seed_*")), key=lambda s: int(s))
    baselines = sorted({p.name for p in args.results.glob("baselines/eval/*/*")},
                       key=lambda p: (POLICY_ORDER.index(p) if p in POLICY_ORDER else 99, p))
    if not seeds and not baselines:
        print(f"make_obstacle_table.py: no seed_* or baselines under {args.results}", file=sys.stderr)
        return 2

    missing, csv_rows = [], []
    header = ("| layout | terrain | policy | success (mean over seeds) | spread | per seed | without contact | "
              "collision steps / episode | mean steps | plans | fallbacks | recoveries | grid path |")
    lines = [header, "|---|---|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for layout, terrain in rows:
        runs = [("checkpoint", [(s, args.results / f"seed_{s}/eval/{layout}/checkpoint/{terrain}_summary.csv")
                                for s in seeds])]
        runs += [(p, [("-", args.results / f"baselines/eval/{layout}/{p}/{terrain}_summary.csv")]) for p in baselines]
        for policy, paths in runs:
            if not paths:
                continue
            summaries = []
            for seed, path in paths:
                if path.exists() and episodes_path(path).exists():
                    summaries.append((seed, read_summary(path), contact_free_share(path), navigation_means(path)))
                else:
                    missing.append(f"{policy} on {layout} / {terrain}" + (f" (seed {seed})" if seed != "-" else ""))
            if len(summaries) != len(paths):
                continue
            success = [float(r["efficiency"]) for _, r, _, _ in summaries]
            clean = statistics.mean(c for _, _, c, _ in summaries)
            collisions = statistics.mean(float(r["mean_collision_steps"]) for _, r, _, _ in summaries)
            steps = statistics.mean(float(r["mean_steps"]) for _, r, _, _ in summaries)
            navigation = [n for _, _, _, n in summaries if n is not None]
            counts = {key: (statistics.mean(n[key] for n in navigation)
                            if len(navigation) == len(summaries) and all(n[key] is not None for n in navigation)
                            else None) for key in NAVIGATION_COUNTS}
            per_seed = " / ".join(f"{v:.0%}" for v in success) if policy == "checkpoint" else ""
            lines.append(f"| {layout} | {terrain} | {policy} | {statistics.mean(success):.0%} | {spread(success)} | "
                         f"{per_seed} | {clean:.0%} | {collisions:.2f} | {steps:.1f} | "
                         + " | ".join("" if v is None else f"{v:.1f}" for v in counts.values()) + " |")
            csv_rows.append({"layout": layout, "terrain": terrain, "policy": policy, "runs": len(summaries),
                             "success_mean": f"{statistics.mean(success):.4f}",
                             "success_min": f"{min(success):.4f}", "success_max": f"{max(success):.4f}",
                             "contact_free_success": f"{clean:.4f}",
                             "collision_steps": f"{collisions:.4f}", "mean_steps": f"{steps:.4f}",
                             **{k: "" if v is None else f"{v:.4f}" for k, v in counts.items()}})
    if missing:
        print("make_obstacle_table.py: missing evaluations (a node failed?): " + ", ".join(missing), file=sys.stderr)
        return 1
    text = "\n".join(["# The obstacle task (measured)", "",
                      f"Learned policy: best.pt of seeds {', '.join(seeds) or '-'}; "
                      "success = the share of episodes that reached the goal; without contact = the share that reached it "
                      "with no step in contact with an obstacle.", ""] + lines) + "\n"
    print(text)
    if args.out_md:
        args.out_md.write_text(text)
    if args.out_csv:
        with args.out_csv.open("w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(csv_rows[0].keys()) if csv_rows else ["layout"],
                                    lineterminator="\n")
            writer.writeheader()
            writer.writerows(csv_rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
