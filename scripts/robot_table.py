#!/usr/bin/python3
"""The tables and the robustness plot of the controller over ROS from scripts/robot_results.sh's runs.

usage: robot_table.py [RESULTS_DIR] [--md FILE] [--plot FILE] [--commit HASH]

RESULTS_DIR defaults to results/robot; writes docs/results/robot.md and docs/results/robot_robustness.png
(the parts not measured yet are listed as such).
"""
import argparse
import csv
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TERRAINS = ['concrete', 'default', 'metallic', 'mud', 'wooden']
LEVELS = {  # robustness: fault -> [(stem, level shown)], level 0 the run without faults
    'pose noise [cm / deg]': [('none', 0)] + [('noise_%dcm' % k, k) for k in range(1, 6)],
    'pose latency [ms]': [('none', 0)] + [('latency_%d00ms' % k, 100 * k) for k in range(1, 6)],
    'pose drops [%]': [('none', 0)] + [('drops_%d0pct' % k, 10 * k) for k in range(1, 6)],
}


def read(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


def summary(directory, policy, stem):
    rows = read(os.path.join(directory, policy, stem + '_summary.csv'))
    return rows[0] if rows else None


def episodes(directory, policy, stem):
    return read(os.path.join(directory, policy, stem + '_episodes.csv')) or []


def mean(values):
    return sum(values) / len(values) if values else float('nan')


def lockstep_table(root, w):
    w('## Lockstep, no faults: over ROS against one process')
    w('')
    w('The shipped `models/best.pt`, Table II\'s 50 starts and goals (seed 2021) on each terrain: '
      '`snake_controller` driving `snake_robot_sim` over ROS in lockstep, and `snake_evaluate` in one process.')
    w('')
    w('| terrain | reached over ROS | reached in one process | mean steps over ROS | in one process | '
      'episodes with the same actions |')
    w('|---|---:|---:|---:|---:|---:|')
    for terrain in TERRAINS:
        rows = read(os.path.join(root, 'lockstep', 'checkpoint', terrain + '_comparison.csv'))
        if not rows:
            w('| %s | not measured | | | | |' % terrain)
            continue
        w('| %s | %d/%d | %d/%d | %.2f | %.2f | %d/%d |' % (
            terrain, sum(r['ros_reached'] == '1' for r in rows), len(rows),
            sum(r['in_process_reached'] == '1' for r in rows), len(rows),
            mean([int(r['ros_steps']) for r in rows]), mean([int(r['in_process_steps']) for r in rows]),
            sum(r['same_actions'] == '1' for r in rows), len(rows)))
    w('')


def faults_table(root, w):
    w('## A lab\'s faults together, lockstep')
    w('')
    w('`config/faults/lab.yaml`: pose noise 2 cm and 3 deg (standard deviations), 100 ms pose latency, 10% of '
      'the poses dropped, 50 ms command latency; the same 50 episodes per terrain. Target: at least 47 of 50.')
    w('')
    w('| terrain | reached | mean steps | without faults | late decisions per episode | missed decisions (50 episodes) |')
    w('|---|---:|---:|---:|---:|---:|')
    for terrain in TERRAINS:
        s = summary(os.path.join(root, 'faults'), 'checkpoint', terrain)
        clean = summary(os.path.join(root, 'lockstep'), 'checkpoint', terrain)
        rows = episodes(os.path.join(root, 'faults'), 'checkpoint', terrain)
        if not s:
            w('| %s | not measured | | | | |' % terrain)
            continue
        w('| %s | %s/%s | %s | %s | %.1f | %d |' % (
            terrain, s['successes'], s['episodes'], s['mean_steps'], clean['mean_steps'] if clean else '-',
            mean([int(r['late_decisions']) for r in rows]), sum(int(r['missed_decisions']) for r in rows)))
    w('')


def robustness(root):
    """{fault: {policy: [(level, success %, mean steps, episodes)]}}"""
    out = {}
    for fault, levels in LEVELS.items():
        out[fault] = {}
        for policy in ('checkpoint', 'heuristic'):
            points = []
            for stem, level in levels:
                s = summary(os.path.join(root, 'robustness'), policy, stem)
                if s:
                    points.append((level, 100.0 * int(s['successes']) / int(s['episodes']), float(s['mean_steps']),
                                   int(s['episodes'])))
            out[fault][policy] = points
    return out


def robustness_table(root, w):
    data = robustness(root)
    w('## Robustness on mud: each fault alone')
    w('')
    w('30 episodes per level (the first 30 of seed 2021), lockstep, the learned policy (`models/best.pt`) and '
      'the 15-degree heuristic. Pose noise: k cm on x and y and 2k deg on the yaw (standard deviations). In the '
      'latency rows the watchdog (`pose_timeout`) is 2 x latency + 0.5 s: the stand-in\'s reset leaves the pose '
      'stream silent for one latency after poses captured one latency earlier, and with the default 0.5 s the '
      'watchdog ended 29 of 30 episodes at their start from 300 ms on (a robot that is not moved by hand sees '
      'poses one latency old, so there `pose_timeout` above the latency is enough).')
    w('')
    w('| fault | level | learned: reached | learned: mean steps | heuristic: reached | heuristic: mean steps |')
    w('|---|---:|---:|---:|---:|---:|')
    for fault, by_policy in data.items():
        learned = {p[0]: p for p in by_policy['checkpoint']}
        heuristic = {p[0]: p for p in by_policy['heuristic']}
        for _, level in LEVELS[fault]:
            a, b = learned.get(level), heuristic.get(level)
            w('| %s | %s | %s | %s | %s | %s |' % (
                fault, level, '%.0f%%' % a[1] if a else '-', '%.1f' % a[2] if a else '-',
                '%.0f%%' % b[1] if b else '-', '%.1f' % b[2] if b else '-'))
    w('')
    gaps = []  # (learned - heuristic [points], fault, level)
    for fault, by_policy in data.items():
        heuristic = {p[0]: p[1] for p in by_policy['heuristic']}
        gaps += [(p[1] - heuristic[p[0]], fault, p[0]) for p in by_policy['checkpoint'] if p[0] in heuristic]
    if gaps:
        gap, fault, level = min(gaps)
        w('The learned policy at most %.0f points below the heuristic (%s, level %s).' % (-gap, fault, level)
          if gap < 0 else 'The learned policy is nowhere below the heuristic.')
        w('')
    return data


def plot(data, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharey='row')
    for column, (fault, by_policy) in enumerate(data.items()):
        for policy, label, style in (('checkpoint', 'learned (best.pt)', 'o-'), ('heuristic', 'heuristic', 's--')):
            points = by_policy[policy]
            if not points:
                continue
            levels = [p[0] for p in points]
            axes[0][column].plot(levels, [p[1] for p in points], style, label=label)
            axes[1][column].plot(levels, [p[2] for p in points], style, label=label)
        axes[0][column].set_title(fault)
        axes[1][column].set_xlabel(fault)
        axes[0][column].set_ylim(0, 105)
        axes[0][column].grid(alpha=0.3)
        axes[1][column].grid(alpha=0.3)
    axes[0][0].set_ylabel('reached [%] (30 episodes)')
    axes[1][0].set_ylabel('mean steps')
    axes[0][0].legend(loc='lower left')
    fig.suptitle('The controller over ROS on mud under each fault alone (lockstep)')
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def obstacles_table(root, w):
    w('## The obstacle model among random_static obstacles')
    w('')
    rows = read(os.path.join(root, 'obstacles', 'checkpoint', 'mud_random_static_comparison.csv'))
    if not rows:
        w('Not measured.')
        w('')
        return
    w('`models/obstacles.pt` with the range sensor\'s `LaserScan` over ROS, 50 episodes on mud (seed 2021), '
      'lockstep. Target: at least 47 of 50.')
    w('')
    w('| | reached | mean steps | episodes with the same actions |')
    w('|---|---:|---:|---:|')
    w('| over ROS | %d/%d | %.2f | %d/%d |' % (sum(r['ros_reached'] == '1' for r in rows), len(rows),
                                               mean([int(r['ros_steps']) for r in rows]),
                                               sum(r['same_actions'] == '1' for r in rows), len(rows)))
    w('| in one process (snake_evaluate) | %d/%d | %.2f | |' % (
        sum(r['in_process_reached'] == '1' for r in rows), len(rows), mean([int(r['in_process_steps']) for r in rows])))
    w('')


def real_time_table(root, w):
    w('## Real time, no faults, mud')
    w('')
    s = summary(os.path.join(root, 'real_time'), 'checkpoint', 'mud')
    rows = episodes(os.path.join(root, 'real_time'), 'checkpoint', 'mud')
    if not s:
        w('Not measured.')
        w('')
        return
    w('The stand-in stepping every 1/120 s of wall time, 20 goals. An episode whose simulated time ran more than '
      '5% slower than the wall clock, or that missed a decision, is invalid (not counted). Target: at least 19 '
      'of 20.')
    w('')
    w('| reached | mean steps | invalid episodes | late decisions (all episodes) | simulated / wall time |')
    w('|---:|---:|---:|---:|---:|')
    sim = sum(float(r['sim_time']) for r in rows)
    wall = sum(float(r['wall_time']) for r in rows)
    w('| %s/%s | %s | %s | %d | %.3f |' % (s['successes'], s['episodes'], s['mean_steps'], s['invalid_episodes'],
                                            sum(int(r['late_decisions']) for r in rows), sim / wall if wall else 0))
    w('')


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('results', nargs='?', default=os.path.join(REPO, 'results', 'robot'))
    parser.add_argument('--md', default=os.path.join(REPO, 'docs', 'results', 'robot.md'))
    parser.add_argument('--plot', default=os.path.join(REPO, 'docs', 'results', 'robot_robustness.png'))
    parser.add_argument('--commit', default='')
    args = parser.parse_args()
    commit = args.commit or subprocess.run(['git', '-C', REPO, 'rev-parse', '--short', 'HEAD'],
                                           stdout=subprocess.PIPE, text=True).stdout.strip()
    lines = []
    w = lines.append
    w('# The controller over ROS against the stand-in')
    w('')
    w('Measured with `scripts/robot_results.sh` (each run `scripts/robot_eval.py`) at commit %s; this page by '
      '`scripts/robot_table.py`. Back to [robot.md](../robot.md).' % commit)
    w('')
    lockstep_table(args.results, w)
    faults_table(args.results, w)
    data = robustness_table(args.results, w)
    if any(points for by_policy in data.values() for points in by_policy.values()):
        plot(data, args.plot)
        w('![success and steps against each fault](%s)' % os.path.basename(args.plot))
        w('')
    obstacles_table(args.results, w)
    real_time_table(args.results, w)
    with open(args.md, 'w') as f:
        f.write('\n'.join(lines))
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
