#!/usr/bin/env python3
"""Makes the paper's Figures 7-10 (PNG) from the CSV logs of one training run and its evaluations.

usage: plot_results.py --train RUN_DIR [--eval EVAL_DIR] --out OUT_DIR [--window N] [--epsilon-final 0.1]
(without --eval only the learning curves, Figures 7 and 8)

RUN_DIR holds the trainer's steps.csv and episodes.csv; EVAL_DIR holds the evaluate_node files
<terrain>_episodes.csv of the learned policy. Run it with Debian's /usr/bin/python3 (matplotlib).
"""
import argparse
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TERRAINS = ["concrete", "default", "metallic", "mud", "wooden"]


def read_csv(path: Path):
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def column(rows, name, kind=float):
    return [kind(row[name]) for row in rows]


def rolling(values, window):
    """Rolling mean and standard deviation over the last `window` values (fewer at the start)."""
    means, stds = [], []
    total, total_sq, queue = 0.0, 0.0, []
    for value in values:
        queue.append(value)
        total += value
        total_sq += value * value
        if len(queue) > window:
            old = queue.pop(0)
            total -= old
            total_sq -= old * old
        n = len(queue)
        mean = total / n
        means.append(mean)
        stds.append(math.sqrt(max(total_sq / n - mean * mean, 0.0)))
    return means, stds


def as_bool(text):
    return str(text).strip().lower() in ("1", "true", "yes")


def figure7(steps, out: Path, window: int, epsilon_final: float):
    step = column(steps, "step")
    reward = column(steps, "reward")
    epsilon = column(steps, "epsilon")
    mean, std = rolling(reward, window)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(step, mean, color="tab:blue", label=f"rolling mean step reward ({window} steps)")
    ax.fill_between(step, [m - s for m, s in zip(mean, std)], [m + s for m, s in zip(mean, std)],
                    color="tab:blue", alpha=0.25, label="rolling std")
    reached = next((s for s, e in zip(step, epsilon) if e <= epsilon_final + 1e-9), None)
    if reached is not None:
        ax.axvline(reached, color="tab:red", linestyle=":", label=f"epsilon = {epsilon_final} (step {int(reached)})")
    else:  # the run ended before the schedule's end (our snake needs fewer steps than the paper's)
        ax.plot([], [], color="tab:red", linestyle=":",
                label=f"epsilon = {epsilon_final} not reached (last step {int(step[-1])}, epsilon {epsilon[-1]:.3f})")
    ax.set_xlabel("training step")
    ax.set_ylabel("step reward")
    ax.set_title("Fig. 7: step reward during training (mud)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def reward_and_steps(rows, out: Path, window: int, title: str, x_label: str):
    episode = list(range(1, len(rows) + 1))
    reward_mean, _ = rolling(column(rows, "reward"), window)
    steps_mean, _ = rolling(column(rows, "steps"), window)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(episode, reward_mean, color="tab:blue", label=f"rolling mean reward ({window} episodes)")
    ax.set_xlabel(x_label)
    ax.set_ylabel("reward per episode", color="tab:blue")
    other = ax.twinx()
    other.plot(episode, steps_mean, color="tab:green", label=f"rolling mean steps ({window} episodes)")
    other.set_ylabel("steps per episode", color="tab:green")
    ax.set_title(title)
    lines = ax.get_legend_handles_labels()
    lines2 = other.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="center right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def figure10(eval_dir: Path, out: Path):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    markers = {"concrete": "o", "default": "s", "metallic": "^", "mud": "D", "wooden": "v"}
    found = 0
    for terrain in TERRAINS:
        path = eval_dir / f"{terrain}_episodes.csv"
        if not path.exists():
            continue
        rows = read_csv(path)
        found += 1
        episodes = column(rows, "episode", int)
        steps = column(rows, "steps", int)
        ax.plot(episodes, steps, marker=markers[terrain], markersize=4, linewidth=1, label=terrain)
        missed = [(e, s) for e, s, r in zip(episodes, steps, rows) if not as_bool(r["reached_goal"])]
        if missed:
            ax.scatter([e for e, _ in missed], [s for _, s in missed], s=80, facecolors="none",
                       edgecolors="red", linewidths=1.5, zorder=5)
    ax.axhline(40, color="grey", linestyle=":", linewidth=1)
    ax.set_xlabel("test episode")
    ax.set_ylabel("steps")
    ax.set_title("Fig. 10: steps per test episode on every terrain (red circle: goal not reached)")
    ax.legend(ncol=5, loc="upper center")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--train", type=Path, required=True)
    parser.add_argument("--eval", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--window", type=int, default=50)
    parser.add_argument("--step-window", type=int, default=500)
    parser.add_argument("--epsilon-final", type=float, default=0.1)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    needs = [args.train / "steps.csv", args.train / "episodes.csv"] + ([args.eval / "mud_episodes.csv"] if args.eval else [])
    for needed in needs:
        if not needed.exists():
            print(f"plot_results.py: missing {needed}", file=sys.stderr)
            return 2
    figure7(read_csv(args.train / "steps.csv"), args.out / "fig7_step_reward.png", args.step_window,
            args.epsilon_final)
    reward_and_steps(read_csv(args.train / "episodes.csv"), args.out / "fig8_training_episodes.png", args.window,
                     "Fig. 8: reward and steps per training episode (mud)", "training episode")
    if args.eval:
        reward_and_steps(read_csv(args.eval / "mud_episodes.csv"), args.out / "fig9_test_mud.png", 5,
                         "Fig. 9: learned policy tested on mud", "test episode")
        figure10(args.eval, args.out / "fig10_steps_per_terrain.png")
    print(f"figures written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
