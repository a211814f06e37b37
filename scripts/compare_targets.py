#!/usr/bin/env python3
"""DQN (Eq. 6) against Double-DQN (Eq. 7) on the same seeds: efficiency per terrain and overestimation.

usage: compare_targets.py --double RESULTS_DIR --dqn RESULTS_DIR [--out-md FILE]

Each RESULTS_DIR is a run of scripts/run.sh (seed_<S>/train/steps.csv, seed_<S>/eval/checkpoint/*_summary.csv).
"""
import argparse
import csv
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from overestimation import overestimation  # noqa: E402

TERRAINS = ["concrete", "default", "metallic", "mud", "wooden"]


def summarize(results: Path):
    seeds = sorted(results.glob("seed_*"), key=lambda p: int(p.name.split("_")[1]))
    efficiency = {t: [] for t in TERRAINS}
    over = []
    for seed_dir in seeds:
        for terrain in TERRAINS:
            path = seed_dir / "eval" / "checkpoint" / f"{terrain}_summary.csv"
            if path.exists():
                with path.open(newline="") as handle:
                    efficiency[terrain].append(float(next(csv.DictReader(handle))["efficiency"]))
        if (seed_dir / "train" / "steps.csv").exists():
            over.append(overestimation(seed_dir / "train", 0.98, 200, 100.0)[0])
    return [s.name for s in seeds], efficiency, over


def spread(values, scale=1.0, digits=0):
    if not values:
        return "n/a"
    mean = statistics.fmean(values) * scale
    return f"{mean:.{digits}f} ({min(values) * scale:.{digits}f}..{max(values) * scale:.{digits}f})"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--double", type=Path, required=True)
    parser.add_argument("--dqn", type=Path, required=True)
    parser.add_argument("--out-md", type=Path)
    args = parser.parse_args()
    lines = ["| target | seeds | " + " | ".join(f"{t} efficiency [%]" for t in TERRAINS) +
             " | overestimation: mean max-Q minus observed return (min..max over seeds) |",
             "|---|---|" + "---:|" * len(TERRAINS) + "---:|"]
    for label, results in (("Double-DQN (Eq. 7)", args.double), ("DQN (Eq. 6)", args.dqn)):
        seeds, efficiency, over = summarize(results)
        lines.append(f"| {label} | {', '.join(s.split('_')[1] for s in seeds)} | " +
                     " | ".join(spread(efficiency[t], 100.0) for t in TERRAINS) + f" | {spread(over, 1.0, 2)} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out_md:
        args.out_md.write_text("# DQN vs Double-DQN (same seeds)\n\n" + text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
