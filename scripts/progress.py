#!/usr/bin/env python3
"""Prints one progress line per training run every few seconds until every run has finished.

usage: progress.py --episodes N [--interval S] RUN_DIR [RUN_DIR ...]

Reads each RUN_DIR/episodes.csv (written by the trainer as it goes) and prints the episode, epsilon, the
rolling mean reward and steps over the last 50 episodes, the step rate and a time estimate. Ends when
every RUN_DIR has N episodes or a file RUN_DIR/../done.<name> appears (the launcher writes it on exit).
"""
import argparse
import csv
import sys
import time
from pathlib import Path


def last_rows(path: Path, window: int):
    try:
        with path.open(newline="") as handle:
            rows = list(csv.DictReader(handle))
    except (OSError, csv.Error):
        return []
    return rows[-window:] if rows else []


def fmt_duration(seconds: float) -> str:
    seconds = max(0, int(seconds))
    return f"{seconds // 60}m{seconds % 60:02d}s"


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, required=True)
    parser.add_argument("--interval", type=float, default=15.0)
    parser.add_argument("--window", type=int, default=50)
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    first_seen = {}  # run -> (time, steps) when its first episode was seen: the rate is per run
    while True:
        finished = 0
        for run in args.runs:
            rows = last_rows(run / "episodes.csv", args.window)
            done_marker = run.parent / f"done.{run.name}"
            if not rows:
                print(f"[progress] {run}: starting", flush=True)
                finished += done_marker.exists()
                continue
            last = rows[-1]
            episode = int(last["episode"])
            steps = int(last["total_steps"])
            mean_reward = sum(float(r["reward"]) for r in rows) / len(rows)
            mean_steps = sum(float(r["steps"]) for r in rows) / len(rows)
            goals = sum(int(r["reached_goal"]) for r in rows)
            now = time.monotonic()
            seen_at, seen_steps = first_seen.setdefault(run, (now, steps))
            rate = (steps - seen_steps) / (now - seen_at) if now > seen_at else 0.0
            remaining = max(args.episodes - episode, 0) * mean_steps
            eta = remaining / rate if rate > 0 else float("inf")
            print(f"[progress] {run.parent.name}/{run.name}: episode {episode}/{args.episodes}, "
                  f"epsilon {float(last['epsilon']):.3f}, rolling reward {mean_reward:.1f}, rolling steps "
                  f"{mean_steps:.1f}, goals {goals}/{len(rows)}, {rate:.0f} steps/s, "
                  f"eta {fmt_duration(eta) if rate > 0 else '-'}",
                  flush=True)
            finished += episode >= args.episodes or done_marker.exists()
        if finished == len(args.runs):
            return 0
        time.sleep(args.interval)


if __name__ == "__main__":
    sys.exit(main())
