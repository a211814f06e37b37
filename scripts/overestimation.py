#!/usr/bin/env python3
"""Overestimation of the learned Q-values: mean predicted max-Q minus the observed discounted return.

usage: overestimation.py [--gamma 0.98] [--last-episodes 200] RUN_DIR [RUN_DIR ...]

For every step t of the last N training episodes of each run (RUN_DIR/steps.csv, as the trainer writes it)
the online net's prediction max_a Q(s_t, a) is compared with the return observed from that step,
G_t = r_t + gamma r_{t+1} + ... to the end of the episode. Only episodes that ended at the goal
(terminated) are used, because there G_t is complete; in a truncated episode the return after step 100 is
unknown. The returns are those of the behaviour policy (epsilon-greedy, epsilon about 0.15 at the end of
the paper's protocol), so a small positive bias is expected for any unbiased estimator; the comparison
between DQN and Double-DQN on the same seeds is what matters. Prints one line per run and the mean.
"""
import argparse
import csv
import statistics
import sys
from pathlib import Path


def episodes_of(path: Path):
    """{episode: [(reward, max_q), ...]} in step order."""
    episodes = {}
    with path.open(newline="") as handle:
        for row in csv.DictReader(handle):
            episodes.setdefault(int(row["episode"]), []).append((float(row["reward"]), float(row["max_q"])))
    return episodes


def overestimation(run: Path, gamma: float, last: int, goal_reward: float):
    episodes = episodes_of(run / "steps.csv")
    chosen = sorted(episodes)[-last:]
    gaps, used = [], 0
    for episode in chosen:
        steps = episodes[episode]
        if steps[-1][0] < goal_reward - 1e-9:  # not terminated at the goal: the return is incomplete
            continue
        used += 1
        ret = 0.0
        for reward, max_q in reversed(steps):
            ret = reward + gamma * ret
            gaps.append(max_q - ret)
    return (statistics.fmean(gaps) if gaps else float("nan")), used, len(gaps)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gamma", type=float, default=0.98)
    parser.add_argument("--last-episodes", type=int, default=200)
    parser.add_argument("--goal-reward", type=float, default=100.0)
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    values = []
    for run in args.runs:
        if not (run / "steps.csv").exists():
            print(f"overestimation.py: missing {run / 'steps.csv'}", file=sys.stderr)
            return 2
        value, used, steps = overestimation(run, args.gamma, args.last_episodes, args.goal_reward)
        values.append(value)
        print(f"{run}: mean(max Q - G) = {value:+.2f} over {steps} steps of {used} goal episodes")
    print(f"mean over runs: {statistics.fmean(values):+.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
