#!/usr/bin/env python3
"""Prints one progress line per training run every few seconds until every run has finished.

usage: progress.py --episodes N [--interval S] [--floor S] [--config-dir DIR] RUN_DIR [RUN_DIR ...]
       progress.py --replay [--cores N] [--idle RATE] [--config-dir DIR] RUN_DIR [RUN_DIR ...]
                                                         (how good the estimate was on finished runs)

Reads each RUN_DIR/episodes.csv (and validation.csv) as the trainer writes them and prints the episode,
epsilon, the rolling mean reward and steps over the last 50 episodes, the step rate and an estimate of the
time left (estimate_remaining). Ends when every RUN_DIR has N episodes or a file RUN_DIR/../done.<name>
appears (the launcher writes it on exit). The run's settings (episodes, max_episode_steps, the epsilon
schedule, the validations) come from DIR/ddqn.yaml (default the package's config/) with RUN_DIR/../overrides.yaml
merged over it when that file exists (scripts/run.sh writes one per training). Run it with Debian's
/usr/bin/python3 (PyYAML).

--replay replays a finished RUN_DIR as if it were live: after every 1% of the episodes it estimates the time
left from the rows written so far and compares it with the time the rest really took (the trainer's
wall_time of the remaining episodes and validations); prints the ratio estimate / truth at each point, that of
the steps left, and the worst ones from 10% of the episodes on with the points off the target (within 25%, or
the estimate and the truth both under --floor, where the line says "under"). --idle RATE replays the same
episodes with the wall times of a machine that runs nothing else (on_idle_machine).
"""
import argparse
import csv
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))  # beside it, however it is loaded
from merge_yaml import merge  # noqa: E402  (the overrides' merge, as run.sh applies it)

REPO = Path(__file__).resolve().parent.parent

# The recent episodes that give the estimate its share of goals and greedy steps per episode [episodes].
WINDOW = 50
# The step rate is that of the last RATE_SECONDS of training (at least RATE_EPISODES episodes): the rate of
# now, which changes when what shares the cores does (a training ends, an evaluation starts) [s], [episodes].
RATE_SECONDS = 30.0
RATE_EPISODES = 5
# Priors for the part of the training still to learn, from the recorded main jobs of Table I's schedule on
# mud (docs/main_job.md, "The time estimate"): the epsilon by which the policy reaches nearly every goal
# (the rolling share of goals reached 0.9 at epsilon 0.22-0.56 in six trainings, median 0.40), and the
# greedy steps per episode [steps] of the learned policy (the mean over the goal-reaching episodes of their
# second halves: 13.0-17.4, 14.1 over all six).
LEARNED_EPSILON = 0.4
LEARNED_GREEDY_STEPS = 14.0
# Below this the progress line says "under FLOOR" instead of a time [s]: the last few episodes, where a
# few seconds either way are a large share and the line (every 20 s in run.sh) shows at most one more.
FLOOR = 10.0


@dataclass
class Schedule:
    """What the run's configuration says about its length (config/ddqn.yaml, Table I)."""
    episodes: int = 662               # training.episodes
    max_episode_steps: int = 100      # training.max_episode_steps [steps]
    epsilon_initial: float = 1.0      # agent.epsilon_initial
    epsilon_final: float = 0.1        # agent.epsilon_final
    epsilon_decay_steps: int = 20000  # agent.epsilon_decay_steps [steps]
    epsilon_update_every: int = 1     # agent.epsilon_update_every [steps]
    validation_every: int = 0         # training.validation_every; 0: no validations [episodes]
    validation_episodes: int = 0      # training.validation_episodes [episodes]

    def epsilon(self, step: float) -> float:
        """Epsilon at environment step `step` (snake_ddqn::EpsilonSchedule::value)."""
        s = max(0, int(step)) // self.epsilon_update_every * self.epsilon_update_every
        if s >= self.epsilon_decay_steps:
            return self.epsilon_final
        return self.epsilon_initial + (self.epsilon_final - self.epsilon_initial) * s / self.epsilon_decay_steps

    def validations_after(self, episode: int) -> int:
        """Validations still to come after `episode`: every validation_every episodes and after the last."""
        if self.validation_every <= 0 or episode >= self.episodes:
            return 0
        count = self.episodes // self.validation_every - episode // self.validation_every
        return count + (self.episodes % self.validation_every != 0)


def load_schedule(config_dir: Path, overrides: list) -> Schedule:
    """The schedule of DIR/ddqn.yaml with the override files merged over it in order (missing ones skipped)."""
    document = {}
    for path in [config_dir / "ddqn.yaml"] + [Path(p) for p in overrides]:
        if path.exists():
            with path.open() as handle:
                document = merge(document, yaml.safe_load(handle) or {})
    agent = document.get("agent") or {}
    training = document.get("training") or {}
    s = Schedule()
    s.episodes = int(training.get("episodes", s.episodes))
    s.max_episode_steps = int(training.get("max_episode_steps", s.max_episode_steps))
    s.epsilon_initial = float(agent.get("epsilon_initial", s.epsilon_initial))
    s.epsilon_final = float(agent.get("epsilon_final", s.epsilon_final))
    s.epsilon_decay_steps = int(agent.get("epsilon_decay_steps", s.epsilon_decay_steps))
    s.epsilon_update_every = int(agent.get("epsilon_update_every", s.epsilon_update_every))
    if training.get("model_selection", "episode_reward") == "validation":
        s.validation_every = int(training.get("validation_every", 25))
        s.validation_episodes = int(training.get("validation_episodes", 20))
    return s


def read_rows(path: Path):
    try:
        with path.open(newline="") as handle:
            return list(csv.DictReader(handle))
    except (OSError, csv.Error):
        return []


def length_at(epsilon: float, greedy_steps: float, max_steps: int) -> float:
    """The expected length [steps] of an episode at `epsilon`: greedy_steps / (1 - epsilon), clamped to
    [1, max_steps].

    Why: a share epsilon of the actions is random, and random gaits on average take the head no nearer the
    goal (the random baseline rarely reaches it in max_steps); the greedy actions do the walking, about
    greedy_steps of them per episode. So the episodes shorten as epsilon falls along the schedule, steeply
    near epsilon 1 and little near epsilon_final.
    """
    if epsilon >= 1.0:
        return float(max_steps)
    return min(float(max_steps), max(1.0, greedy_steps / (1.0 - epsilon)))


def greedy_steps_of(rows: list) -> float:
    """The median over `rows` of steps * (1 - epsilon), the greedy steps of an episode (the median: neither
    the truncated episodes nor the lucky short ones pull it)."""
    values = sorted(float(r["steps"]) * (1.0 - float(r["epsilon"])) for r in rows)
    middle = len(values) // 2
    return values[middle] if len(values) % 2 else (values[middle - 1] + values[middle]) / 2


def reached(row: dict) -> bool:
    """Whether the episode reached its goal (a row without the column counts as one that did)."""
    return row.get("reached_goal", "1") != "0"


def trimmed_mean(values: list, share: float = 0.1) -> float:
    """The mean of `values` without the `share` lowest and the `share` highest of them."""
    values = sorted(values)
    cut = int(len(values) * share)
    kept = values[cut:len(values) - cut] or values
    return sum(kept) / len(kept)


def learned_greedy_steps(rows: list, prior: float = LEARNED_GREEDY_STEPS) -> float:
    """The greedy steps per episode [steps] that the policy will take once it has learned: the trimmed mean
    of steps * (1 - epsilon) over the goal-reaching episodes of `rows`, weighed by their share, and `prior`
    for the rest.

    Why: while the policy still fails most goals, the episodes that reach one are the lucky short ones (3-4
    greedy steps at epsilon 0.75, where the learned policy takes 12-15), and the truncated ones say only
    that the policy has not learned yet; so the prior weighs as much as the share of episodes that fail.
    Once every goal is reached, the measure alone (a trimmed mean: the remaining steps are a sum, which the
    median under-estimates by 10-15%, and a few long ones must not pull it)."""
    goals = [float(r["steps"]) * (1.0 - float(r["epsilon"])) for r in rows if reached(r)]
    if not goals:
        return prior
    share = len(goals) / len(rows)
    return share * trimmed_mean(goals) + (1.0 - share) * prior


def goal_share_at(epsilon: float, now: float, epsilon_now: float, learned_epsilon: float) -> float:
    """The share of episodes that will reach their goal at `epsilon`, from `now` (the share in the window) at
    epsilon_now: rising linearly in epsilon to 1 at learned_epsilon, and 1 from there on (the trainings
    recorded failed 1-4 episodes after the first quarter, a few steps in the total)."""
    if epsilon_now <= learned_epsilon or epsilon <= learned_epsilon:
        return 1.0
    return now + (1.0 - now) * (epsilon_now - epsilon) / (epsilon_now - learned_epsilon)


def rate_window(rows: list, seconds: float = RATE_SECONDS, episodes: int = RATE_EPISODES) -> tuple:
    """(steps, wall_time [s]) of the training's last `seconds` of episodes, at least `episodes` of them (all
    of them while it has fewer)."""
    steps = wall = 0.0
    for count, r in enumerate(reversed(rows), 1):
        steps += float(r["steps"])
        wall += float(r["wall_time"])
        if wall >= seconds and count >= episodes:
            break
    return steps, wall


def rate_of(rows: list) -> float:
    """The training's rate of now [steps/s]: steps over wall_time of rate_window."""
    steps, wall = rate_window(rows)
    return steps / wall if wall > 0 else 0.0


@dataclass
class Estimate:
    seconds: float          # the time left: training steps and validations [s]
    steps: float            # the environment steps left [steps]
    rate: float             # the recent training rate [steps/s]
    validations: int        # validations left
    validation_time: float  # the estimated mean time of one [s]


def estimate_remaining(rows: list, validations: list, schedule: Schedule, window: int = WINDOW,
                       learned_epsilon: float = LEARNED_EPSILON,
                       learned_steps: float = LEARNED_GREEDY_STEPS) -> Estimate:
    """Estimates the time a training has left from its episodes.csv rows and validation.csv rows so far.

    The remaining episodes are walked one by one along the epsilon schedule (epsilon falls with the steps, so
    shorter episodes make it fall more slowly). Each one is, at its starting epsilon, a goal reached in
    length_at() steps with the learned greedy steps (learned_greedy_steps of the last `window` episodes)
    for the share goal_share_at() of them, and for the rest truncated at max_episode_steps (every episode
    that fails in the recorded trainings is). The steps are divided by the rate of now (rate_of: with
    whatever else shares the cores; the first episodes, before min_replay_size, have no gradient steps).
    Each validation still to come is validation_episodes greedy episodes, as many of them reaching their
    goal in length_at(0) steps as goal_share_at() says at that point and the rest truncated (the first
    validation of the recorded run with validations, 7 goals of 20, took 5 times the steps of a learned
    policy's), at the last validation's rate of steps; before the first, at the training rate.

    Why not the greedy steps of now alone (the estimate before): while the policy learns (15-30% of the
    episodes of Table I's schedule), half of the window's episodes are truncated, and a length measured
    then over-estimated the steps left up to 1.9 times; before it, the few goals reached are short ones, and
    it under-estimated them down to 0.7 times.
    """
    recent = rows[-window:]
    episode = int(rows[-1]["episode"])
    total_steps = int(rows[-1]["total_steps"])
    share_now = sum(reached(r) for r in recent) / len(recent)
    greedy_steps = learned_greedy_steps(recent, learned_steps)
    rate = rate_of(rows)
    max_steps = schedule.max_episode_steps
    epsilon_now = schedule.epsilon(total_steps)
    steps = validation_steps = 0.0
    step = float(total_steps)
    validates = schedule.validation_every > 0
    for n in range(episode + 1, schedule.episodes + 1):
        epsilon = schedule.epsilon(step)
        share = goal_share_at(epsilon, share_now, epsilon_now, learned_epsilon)
        length = share * length_at(epsilon, greedy_steps, max_steps) + (1.0 - share) * max_steps
        steps += length
        step += length
        if validates and (n % schedule.validation_every == 0 or n == schedule.episodes):
            # Greedy episodes, as many of them reaching their goals as the training's at this point.
            share = goal_share_at(schedule.epsilon(step), share_now, epsilon_now, learned_epsilon)
            validation_steps += schedule.validation_episodes * (
                share * length_at(0.0, greedy_steps, max_steps) + (1.0 - share) * max_steps)
    left = schedule.validations_after(episode)
    # The validations' steps at the last one's rate (greedy steps learn nothing: faster than training's), or
    # before the first at the training rate.
    validation_rate = rate
    if validations and left > 0:
        last = validations[-1]
        validation_rate = float(last["episodes"]) * float(last["mean_steps"]) / float(last["wall_time"])
    validation_seconds = validation_steps / validation_rate if validation_rate > 0 else 0.0
    validation_time = validation_seconds / left if left else 0.0
    seconds = steps / rate + validation_seconds if rate > 0 else float("inf")
    return Estimate(seconds, steps, rate, left, validation_time)


def share_of(running: int, cores: int) -> float:
    """The cores [1] one of `running` side-by-side trainings gets on `cores` cores (one at most each: the
    trainer's physics and gradient steps take turns, mostly on one core)."""
    return min(1.0, cores / running) if running > 0 else 1.0


def finish_times(seconds_now: list, cores: int) -> list:
    """When each of the trainings that run side by side finishes [s from now], given the time each would
    take at the rate it has now (`seconds_now`, Estimate.seconds): the cores are shared equally (share_of),
    so when one finishes the others speed up.

    Why: at the rate of now alone, three trainings on two cores that end at different times are all
    over-estimated (the last one by up to a half: it trains alone at the end at 1 core instead of 2/3).
    Worked example on 2 cores: two trainings that need 30 s and 60 s at 1 core each: 30 s and 60 s; three
    of 20, 20 and 40 s at 2/3 core each (13.3 core-s, 13.3, 26.7): the first two end after 20 s, the third
    has 13.3 core-s left then, done alone at 1 core 13.3 s later, at 33.3 s.
    """
    share_now = share_of(len(seconds_now), cores)
    work = [s * share_now for s in seconds_now]  # core-seconds left
    finish = [float("inf")] * len(work)
    left = {i for i, w in enumerate(work) if w != float("inf")}
    now = 0.0
    while left:
        share = share_of(len(left), cores)
        first = min(left, key=lambda i: work[i])
        elapsed = work[first] / share
        now += elapsed
        for i in left:
            work[i] -= elapsed * share
        finish[first] = now
        left.remove(first)
    return finish


def elapsed_of(rows: list, validations: list) -> list:
    """elapsed[k]: the trainer's time [s] after its first k episodes and the validations that followed them."""
    validation_after = {}
    for v in validations:
        validation_after[int(v["episode"])] = validation_after.get(int(v["episode"]), 0.0) + float(v["wall_time"])
    elapsed = [0.0]
    for r in rows:
        elapsed.append(elapsed[-1] + float(r["wall_time"]) + validation_after.get(int(r["episode"]), 0.0))
    return elapsed


def window_share(i: int, ended: dict, others: int, span: float, now: float, cores: int) -> float:
    """The mean share of the cores [1] that training `i` had over the last `span` seconds to `now` (its
    elapsed time): `others` trainings beside it then, less those of `ended` {index: elapsed time at its end}
    that had ended by then (the trainings start together, so their elapsed times are one clock)."""
    if span <= 0:
        return share_of(others + 1, cores)
    edges = sorted({now - span, now} | {t for t in ended.values() if now - span < t < now})
    total = 0.0
    for start, end in zip(edges, edges[1:]):
        beside = others - sum(1 for j, t in ended.items() if j != i and t <= start)
        total += (end - start) * share_of(beside + 1, cores)
    return total / span


def side_by_side_estimates(runs: list, cores: int, stopped=frozenset(), window: int = WINDOW) -> list:
    """The time left [s] of each of `runs` [(rows so far, validations so far, schedule)], trainings that run
    side by side now: estimate_remaining of each, then finish_times over those still running (not finished,
    not in `stopped`; a run without rows yet counts as running, as long as the slowest).

    Each estimate is at the rate of its last seconds (rate_of); when a training ended within them, the
    others' rate then was that of a smaller share of the cores than they have now, so it is scaled by their
    share now over their mean share in that window (window_share): without it, the first 30 s after one of
    three trainings on 2 cores ends are over-estimated by up to a half."""
    seconds = [estimate_remaining(rows, v, s, window).seconds if rows else None for rows, v, s in runs]
    running = [i for i, (rows, _, s) in enumerate(runs)
               if i not in stopped and (not rows or int(rows[-1]["episode"]) < s.episodes)]
    ended = {j: elapsed_of(rows, v)[-1] for j, (rows, v, _) in enumerate(runs) if j not in running}
    share_now = share_of(len(running), cores)
    for i in running:
        if seconds[i] is not None and ended:
            rows, validations, _ = runs[i]
            span = rate_window(rows)[1]
            seconds[i] *= window_share(i, ended, len(runs) - 1, span, elapsed_of(rows, validations)[-1],
                                       cores) / share_now
    known = [seconds[i] for i in running if seconds[i] is not None]
    slowest = max(known) if known else float("inf")
    finish = finish_times([seconds[i] if seconds[i] is not None else slowest for i in running], cores)
    result = [0.0] * len(runs)
    for i, t in zip(running, finish):
        result[i] = t
    return result


def replay(runs: list, cores: int):
    """[[(percent, estimate [s], truth [s])] per run] at every 1% of each run's episodes: `runs` are finished
    trainings that ran side by side [(rows, validations, schedule)], started together; at each point every
    run's rows and validations up to that moment (by the trainers' elapsed time) give the estimate
    (side_by_side_estimates), the truth is the time the rest of that run took (see the usage)."""
    elapsed = [elapsed_of(rows, v) for rows, v, _ in runs]
    points = [[] for _ in runs]
    for i, (rows, _, _) in enumerate(runs):
        for percent in range(1, 100):
            k = round(len(rows) * percent / 100)
            if k < 1:
                continue
            now = elapsed[i][k]
            view = []
            for j, (rows_j, validations_j, schedule_j) in enumerate(runs):
                m = k if j == i else sum(1 for t in elapsed[j][1:] if t <= now)
                last_episode = int(rows_j[m - 1]["episode"]) if m else 0
                view.append((rows_j[:m], [v for v in validations_j if int(v["episode"]) <= last_episode], schedule_j))
            estimate = side_by_side_estimates(view, cores)[i]
            points[i].append((percent, estimate, elapsed[i][-1] - now))
    return points


def steps_replay(rows: list, validations: list, schedule: Schedule) -> list:
    """[(percent, estimated steps left, steps really left)] at every 1% of a finished run's episodes: the
    part of the estimate that the machine does not change."""
    points = []
    for percent in range(1, 100):
        k = round(len(rows) * percent / 100)
        if k < 1:
            continue
        done = [v for v in validations if int(v["episode"]) <= int(rows[k - 1]["episode"])]
        estimate = estimate_remaining(rows[:k], done, schedule).steps
        points.append((percent, estimate, int(rows[-1]["total_steps"]) - int(rows[k - 1]["total_steps"])))
    return points


def on_idle_machine(runs: list, cores: int, rate: float) -> list:
    """`runs` [(rows, validations, schedule)] with the wall times they would have taken side by side on
    `cores` cores running nothing else, at `rate` steps/s on a core of its own: each episode's steps and each
    validation's (episodes x mean_steps) at rate x share_of(the trainings still running).

    Why: the recorded runs shared their cores with other work whose load changed while they trained (the
    baselines' evaluations at the start, other jobs), which no estimate from the run can know; this replays
    the same episodes as scripts/run.sh trains them today, so that the estimate of the steps and of the
    cores' sharing is checked on its own."""
    queues = []
    for rows, validations, _ in runs:
        after = {}
        for v in validations:
            after.setdefault(int(v["episode"]), []).append(v)
        queue = []
        for r in rows:
            queue.append([r, float(r["steps"]), 0.0])  # the row, its steps left, its wall time
            queue += [[v, float(v["episodes"]) * float(v["mean_steps"]), 0.0] for v in after.get(int(r["episode"]), [])]
        queues.append(queue)
    position = [0] * len(runs)
    while True:
        running = [i for i in range(len(runs)) if position[i] < len(queues[i])]
        if not running:
            break
        speed = rate * share_of(len(running), cores)
        dt = min(queues[i][position[i]][1] for i in running) / speed
        for i in running:
            item = queues[i][position[i]]
            item[1] -= dt * speed
            item[2] += dt
            if item[1] <= 1e-9:
                position[i] += 1
    result = []
    for (rows, validations, schedule), queue in zip(runs, queues):
        times = {id(item[0]): item[2] for item in queue}
        result.append(([{**r, "wall_time": str(times[id(r)])} for r in rows],
                       [{**v, "wall_time": str(times[id(v)])} for v in validations], schedule))
    return result


def within_target(estimate: float, truth: float, floor: float = FLOOR) -> bool:
    """The target: within 25% of the time left, or both under `floor` (the line then says "under" it)."""
    return abs(estimate - truth) <= 0.25 * truth or (estimate < floor and truth < floor)


def fmt_duration(seconds: float) -> str:
    seconds = max(0, int(seconds))
    return f"{seconds // 60}m{seconds % 60:02d}s"


def fmt_eta(seconds: float, floor: float = FLOOR) -> str:
    """The time left as the progress line prints it: "under 10s" below the floor."""
    return f"under {floor:.0f}s" if seconds < floor else fmt_duration(seconds)


def run_schedule(args, run: Path) -> Schedule:
    schedule = load_schedule(args.config_dir, [run.parent / "overrides.yaml"])
    if args.episodes:
        schedule.episodes = args.episodes
    return schedule


def print_replay(args) -> int:
    runs = []
    for run in args.runs:
        schedule = run_schedule(args, run)
        rows = read_rows(run / "episodes.csv")
        if len(rows) < schedule.episodes:
            print(f"progress.py: {run}: {len(rows)} episodes of {schedule.episodes}: not a finished run",
                  file=sys.stderr)
            return 2
        runs.append((rows, read_rows(run / "validation.csv"), schedule))
    if args.idle:
        runs = on_idle_machine(runs, args.cores, args.idle)
        print(f"on an idle machine: {args.cores} cores, {args.idle:g} steps/s on a core of its own")
    worst, worst_outside, worst_steps, missed = 1.0, 1.0, 1.0, 0
    for run, points, (rows, validations, schedule) in zip(args.runs, replay(runs, args.cores), runs):
        steps = {p: (e, t) for p, e, t in steps_replay(rows, validations, schedule)}
        for percent, estimate, truth in points:
            ratio = estimate / truth if truth > 0 else float("inf")
            steps_ratio = steps[percent][0] / steps[percent][1] if steps[percent][1] > 0 else float("inf")
            floored = estimate < args.floor and truth < args.floor
            print(f"{run}: {percent}%: estimate {estimate:.0f} s, truth {truth:.0f} s, ratio {ratio:.2f}, "
                  f"steps {steps[percent][0]:.0f} of {steps[percent][1]}, ratio {steps_ratio:.2f}"
                  + (f" (both under {args.floor:.0f} s)" if floored else ""))
            if percent < 10:
                continue
            if abs(ratio - 1) > abs(worst - 1):
                worst = ratio
            if not floored and abs(ratio - 1) > abs(worst_outside - 1):
                worst_outside = ratio
            if abs(steps_ratio - 1) > abs(worst_steps - 1):
                worst_steps = steps_ratio
            missed += not within_target(estimate, truth, args.floor)
    print(f"worst ratio from 10% on: {worst:.3f}; where the estimate or the truth is at least {args.floor:.0f} s: "
          f"{worst_outside:.3f}; of the steps: {worst_steps:.3f}; points off the target: {missed}")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, help="the episodes of each run (default: its configuration's)")
    parser.add_argument("--interval", type=float, default=15.0)
    parser.add_argument("--window", type=int, default=WINDOW)
    parser.add_argument("--config-dir", type=Path, default=REPO / "config")
    parser.add_argument("--replay", action="store_true")
    parser.add_argument("--cores", type=int, default=os.cpu_count() or 1,
                        help="the cores the trainings share (default: this machine's)")
    parser.add_argument("--floor", type=float, default=FLOOR,
                        help="below this the line says 'under' it instead of a time [s]")
    parser.add_argument("--idle", type=float, metavar="RATE",
                        help="--replay with the wall times of an idle machine at RATE steps/s per core")
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    if args.replay:
        return print_replay(args)
    schedules = [run_schedule(args, run) for run in args.runs]
    while True:
        view = [(read_rows(run / "episodes.csv"), read_rows(run / "validation.csv"), schedule)
                for run, schedule in zip(args.runs, schedules)]
        # The launcher writes RUN_DIR/../done.<name> when a training's job exits (finished or not).
        stopped = {i for i, run in enumerate(args.runs) if (run.parent / f"done.{run.name}").exists()}
        eta = side_by_side_estimates(view, args.cores, stopped, args.window)
        finished = 0
        for i, (run, (all_rows, validations, schedule)) in enumerate(zip(args.runs, view)):
            rows = all_rows[-args.window:]
            if not rows:
                print(f"[progress] {run}: starting", flush=True)
                finished += i in stopped
                continue
            last = rows[-1]
            episode = int(last["episode"])
            mean_reward = sum(float(r["reward"]) for r in rows) / len(rows)
            mean_steps = sum(float(r["steps"]) for r in rows) / len(rows)
            goals = sum(int(r["reached_goal"]) for r in rows)
            estimate = estimate_remaining(all_rows, validations, schedule, args.window)
            print(f"[progress] {run.parent.name}/{run.name}: episode {episode}/{schedule.episodes}, "
                  f"epsilon {float(last['epsilon']):.3f}, rolling reward {mean_reward:.1f}, rolling steps "
                  f"{mean_steps:.1f}, goals {goals}/{len(rows)}, {estimate.rate:.0f} steps/s, "
                  f"eta {fmt_eta(eta[i], args.floor) if estimate.rate > 0 else '-'} "
                  f"({estimate.steps:.0f} steps, {estimate.validations} validations left)",
                  flush=True)
            finished += episode >= schedule.episodes or i in stopped
        if finished == len(args.runs):
            return 0
        time.sleep(args.interval)


if __name__ == "__main__":
    sys.exit(main())
