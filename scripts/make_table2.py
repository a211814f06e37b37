#!/usr/bin/env python3
"""Builds the paper's Table II from evaluation summaries of several seeds and policies.

usage: make_table2.py --results RESULTS_DIR [--out-md table2.md] [--out-csv table2.csv]

RESULTS_DIR/seed_<S>/eval/<policy>/<terrain>_summary.csv (learned policies) and
RESULTS_DIR/baselines/eval/<policy>/<terrain>_summary.csv are read (as evaluate_node writes them).
Efficiency is reported per seed and as mean and spread (min..max, std) over the seeds.
"""
import argparse
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

TERRAINS = ["concrete", "default", "metallic", "mud", "wooden"]
PAPER_EFFICIENCY = {"concrete": 1.00, "default": 1.00, "metallic": 1.00, "mud": 1.00, "wooden": 0.98}
POLICY_ORDER = ["checkpoint", "heuristic", "random"]


def load(results: Path):
    """{(policy, terrain): {seed: summary_row}}"""
    table = defaultdict(dict)
    for path in sorted(results.glob("*/eval/*/*_summary.csv")):
        run = path.parts[-4]  # seed_<S>, or "baselines" for the policies that do not learn
        seed = run.split("_", 1)[1] if run.startswith("seed_") else "-"
        with path.open(newline="") as handle:
            for row in csv.DictReader(handle):
                table[(row["policy"], row["terrain"])][seed] = row
    return table


def fmt_pct(value):
    return f"{100.0 * value:.0f}%"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--out-md", type=Path)
    parser.add_argument("--out-csv", type=Path)
    args = parser.parse_args()
    table = load(args.results)
    if not table:
        print(f"make_table2.py: no seed_*/eval/*/*_summary.csv under {args.results}", file=sys.stderr)
        return 2
    policies = sorted({p for p, _ in table}, key=lambda p: (POLICY_ORDER.index(p) if p in POLICY_ORDER else 99, p))
    # A terrain that a seed did not evaluate (its node failed) would silently average over fewer seeds.
    missing = []
    for policy in policies:
        seeds = sorted({s for (p, _), runs in table.items() if p == policy for s in runs})
        for terrain in TERRAINS:
            for seed in seeds:
                if seed not in table.get((policy, terrain), {}):
                    missing.append(f"{policy} on {terrain}" + (f" (seed {seed})" if seed != "-" else ""))

    csv_rows = []
    lines = [
        "| policy | terrain | efficiency (mean over seeds) | spread (min..max, std) | per seed | "
        "mean reward | mean steps | mean steps (successful) | total sim time [s] | total wall time [s] | paper |",
        "|---|---|---:|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for policy in policies:
        for terrain in TERRAINS:
            runs = table.get((policy, terrain))
            if not runs:
                continue
            seeds = sorted(runs, key=lambda s: int(s) if s.isdigit() else s)
            eff = [float(runs[s]["efficiency"]) for s in seeds]

            def mean_of(key):
                return statistics.fmean(float(runs[s][key]) for s in seeds)

            success_steps = [float(runs[s]["mean_success_steps"]) for s in seeds
                             if "mean_success_steps" in runs[s] and runs[s]["mean_success_steps"] not in ("", "nan")]
            std = statistics.pstdev(eff) if len(eff) > 1 else 0.0
            paper = fmt_pct(PAPER_EFFICIENCY[terrain]) if policy == "checkpoint" else ""
            lines.append(
                f"| {policy} | {terrain} | {fmt_pct(statistics.fmean(eff))} | {fmt_pct(min(eff))}..{fmt_pct(max(eff))}, "
                f"{100 * std:.1f} pts | {' / '.join(fmt_pct(e) for e in eff)} | {mean_of('mean_reward'):.1f} | "
                f"{mean_of('mean_steps'):.1f} | "
                f"{(statistics.fmean(success_steps) if success_steps else float('nan')):.1f} | "
                f"{mean_of('total_sim_time'):.0f} | {mean_of('total_wall_time'):.1f} | {paper} |")
            csv_rows.append({
                "policy": policy, "terrain": terrain, "seeds": len(seeds),
                "efficiency_mean": statistics.fmean(eff), "efficiency_min": min(eff), "efficiency_max": max(eff),
                "efficiency_std": std, "efficiency_per_seed": " ".join(f"{e:.2f}" for e in eff),
                "mean_reward": mean_of("mean_reward"), "mean_steps": mean_of("mean_steps"),
                "mean_success_steps": statistics.fmean(success_steps) if success_steps else float("nan"),
                "total_sim_time": mean_of("total_sim_time"), "total_wall_time": mean_of("total_wall_time"),
                "paper_efficiency": PAPER_EFFICIENCY[terrain] if policy == "checkpoint" else "",
            })
    text = "\n".join(lines) + "\n"
    if missing:
        text += "\nMISSING (no summary, see the evaluation logs): " + ", ".join(missing) + "\n"
    print(text)
    if args.out_md:
        args.out_md.write_text("# Table II (measured)\n\n" + text)
    if args.out_csv:
        with args.out_csv.open("w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(csv_rows[0].keys()))
            writer.writeheader()
            writer.writerows(csv_rows)
    if missing:
        print("make_table2.py: evaluations missing: " + ", ".join(missing), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
