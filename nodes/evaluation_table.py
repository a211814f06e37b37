#!/usr/bin/env python3
"""Prints the paper's Table II for one policy over several terrains.

Waits until every evaluate_node of evaluate_all.launch has written its summary CSV
(<output_dir>/<terrain>_summary.csv, newer than this node's start), then prints one table,
writes it to <output_dir>/table.txt (and the summary rows to <output_dir>/table.csv) and
exits: 0 when every terrain finished, 1 when one failed (its node ended without a summary).

Private parameters:
  ~output_dir  directory of the summary CSVs (one policy)
  ~policy      checkpoint | heuristic | random (for the title and the output file names)
  ~terrains    list of terrain names; the node of terrain t is /<t>/evaluate_node
  ~timeout     give up after this long [s]; 0 = wait as long as the nodes run
"""
import csv
import os
import sys
import time

import rosnode
import rospy

# A node that has not registered with the master this long after the start is taken as failed [s].
NEVER_STARTED_S = 60.0
POLL_S = 0.5


def read_summary(path):
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 1:
        raise ValueError('%s: expected one summary row, found %d' % (path, len(rows)))
    return rows[0]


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
    failed = set()
    seen = set()
    while not rospy.is_shutdown() and len(summaries) + len(failed) < len(terrains):
        try:
            alive = set(rosnode.get_node_names())
        except rosnode.ROSNodeIOException:
            alive = set()
        for terrain in terrains:
            if terrain in summaries or terrain in failed:
                continue
            path = os.path.join(output_dir, '%s_summary.csv' % terrain)
            if os.path.exists(path) and os.path.getmtime(path) >= start:
                summaries[terrain] = read_summary(path)
                rospy.loginfo('%s: done', terrain)
                continue
            node = '/%s/evaluate_node' % terrain
            if node in alive:
                seen.add(terrain)
            elif terrain in seen or time.time() - start > NEVER_STARTED_S:
                # Ended (or never came up) without a fresh summary; look once more in case it just landed.
                if not (os.path.exists(path) and os.path.getmtime(path) >= start):
                    rospy.logerr('%s: %s ended without writing %s (see its log)', terrain, node, path)
                    failed.add(terrain)
        if timeout > 0.0 and time.time() - start > timeout:
            rospy.logerr('timeout after %.0f s', timeout)
            break
        time.sleep(POLL_S)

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
