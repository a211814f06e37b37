#!/usr/bin/env python3
"""Prints the paper's Table II for one policy over several terrains.

Subscribes to /<terrain>/evaluation/summary (snake_ddqn/EvaluationReport, latched) of every
evaluate_node of evaluate_all.launch and waits for each one's summary, then prints one table,
writes it to <output_dir>/table.txt (and the summary rows, as in <terrain>_summary.csv, to
<output_dir>/table.csv) and exits: 0 when every terrain finished, 1 when one failed (its node
ended without a summary).

Private parameters:
  ~output_dir  where table.txt and table.csv go (the nodes' output_dir)
  ~policy      checkpoint | heuristic | random (for the title and the output file names)
  ~terrains    list of terrain names; the node of terrain t is /<t>/evaluate_node
  ~timeout     give up after this long [s]; 0 = wait as long as the nodes run
"""
import csv
import os
import sys
import threading
import time

import rosnode
import rospy

from snake_ddqn.msg import EvaluationReport

# A node that has not registered with the master this long after the start is taken as failed [s].
NEVER_STARTED_S = 60.0
# A node gone this long without its summary having arrived has failed (the message may trail the node) [s].
GONE_GRACE_S = 3.0
POLL_S = 0.5
# The columns of <terrain>_summary.csv, numbers as evaluate_node writes them (%.6g, nan).
SUMMARY_COLUMNS = ('terrain', 'policy', 'episodes', 'successes', 'failures', 'efficiency', 'mean_reward',
                   'mean_steps', 'mean_success_steps', 'total_sim_time', 'total_wall_time', 'mean_collision_steps')


def summary_row(msg):
    """The <terrain>_summary.csv row of an EvaluationReport, as a dict of strings."""
    row = {}
    for column in SUMMARY_COLUMNS:
        value = getattr(msg, column)
        row[column] = ('%.6g' % value if value == value else 'nan') if isinstance(value, float) else str(value)
    return row


def format_table(policy, rows, failed):
    header = ('terrain', 'episodes', 'efficiency', 'mean reward', 'mean steps', 'sim time [s]', 'wall time [s]')
    lines = []
    for terrain, row in rows:
        if row is None:
            lines.append((terrain, '-', 'FAILED' if terrain in failed else 'missing', '-', '-', '-', '-'))
            continue
        lines.append((terrain, row['episodes'], '%.0f %%' % (100.0 * float(row['efficiency'])),
                      '%.2f' % float(row['mean_reward']), '%.1f' % float(row['mean_steps']),
                      '%.1f' % float(row['total_sim_time']), '%.1f' % float(row['total_wall_time'])))
    widths = [max(len(str(x)) for x in column) for column in zip(header, *lines)]
    out = ['Evaluation of policy "%s" (the paper\'s Table II)' % policy]
    out.append('  '.join(h.ljust(w) for h, w in zip(header, widths)))
    out.append('  '.join('-' * w for w in widths))
    for line in lines:
        out.append('  '.join(str(x).rjust(w) if i else str(x).ljust(w) for i, (x, w) in enumerate(zip(line, widths))))
    return '\n'.join(out)


def main():
    rospy.init_node('evaluation_table')
    output_dir = rospy.get_param('~output_dir')
    policy = rospy.get_param('~policy')
    terrains = rospy.get_param('~terrains')
    timeout = float(rospy.get_param('~timeout', 0.0))
    start = time.time()

    summaries = {}
    lock = threading.Lock()

    def on_summary(msg, terrain):
        with lock:
            if terrain not in summaries:
                summaries[terrain] = summary_row(msg)
                rospy.loginfo('%s: done', terrain)

    subscribers = [rospy.Subscriber('/%s/evaluation/summary' % t, EvaluationReport, on_summary, t)
                   for t in terrains]
    failed = set()
    seen = set()
    gone_since = {}
    while not rospy.is_shutdown():
        with lock:
            done = set(summaries)
        if len(done) + len(failed) >= len(terrains):
            break
        try:
            alive = set(rosnode.get_node_names())
        except rosnode.ROSNodeIOException:
            alive = set()
        now = time.time()
        for terrain in terrains:
            if terrain in done or terrain in failed:
                continue
            node = '/%s/evaluate_node' % terrain
            if node in alive:
                seen.add(terrain)
                gone_since.pop(terrain, None)
            elif terrain in seen or now - start > NEVER_STARTED_S:
                gone_since.setdefault(terrain, now)
                if now - gone_since[terrain] > GONE_GRACE_S:
                    rospy.logerr('%s: %s ended without publishing its evaluation/summary (see its log)', terrain, node)
                    failed.add(terrain)
        if timeout > 0.0 and now - start > timeout:
            rospy.logerr('timeout after %.0f s', timeout)
            break
        time.sleep(POLL_S)
    for subscriber in subscribers:
        subscriber.unregister()

    with lock:
        summaries = dict(summaries)
    rows = [(t, summaries.get(t)) for t in terrains]
    table = format_table(policy, rows, failed)
    print(table, flush=True)
    os.makedirs(output_dir, exist_ok=True)
    with open(os.path.join(output_dir, 'table.txt'), 'w') as f:
        f.write(table + '\n')
    with open(os.path.join(output_dir, 'table.csv'), 'w', newline='') as f:
        writer = None
        for _, row in rows:
            if row is None:
                continue
            if writer is None:
                writer = csv.DictWriter(f, fieldnames=list(row.keys()))
                writer.writeheader()
            writer.writerow(row)
    return 0 if len(summaries) == len(terrains) else 1


if __name__ == '__main__':
    sys.exit(main())
