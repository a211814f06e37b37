#!/usr/bin/python3
"""Evaluation episodes over ROS: snake_controller driving the stand-in snake_robot_sim (robot_sim.launch),
each episode's start and goal placed through ~reset_episode, its goal sent with actionlib's
SimpleActionClient on move_base, as a lab's client would.

usage: robot_eval.py --out DIR [--terrain NAME] [--episodes N] [--seed N] [--policy checkpoint|heuristic|avoider]
                     [--checkpoint FILE] [--task paper|obstacles] [--map NAME] [--faults FILE]
                     [--mode lockstep|real_time] [--pose-timeout S] [--overrides FILE] [--stem NAME] [--compare]
                     [--port N | --attach]

Writes DIR/<policy>/<stem>_episodes.csv and <stem>_summary.csv with snake_evaluate's columns (reward and
failed and collision_steps are empty: the controller does not observe them), then the controller's own: result,
late_decisions, missed_decisions, limited_commands, valid; and <stem>_actions.csv (each episode's actions,
0 rectilinear, 1 left, 2 right serpentine). Episode i (1-based) is snake_evaluate's episode i of the same
seed. With --overrides config/planner.yaml (any file with navigation enabled) the controller steers by the plan
and <stem>_navigation.csv holds each episode's counts (plans, fallback_actions, recoveries, grid_path_actions), the columns of
snake_evaluate's. Resumable: <stem>_run.yaml keeps the arguments; run again with the same ones, it goes on after the
last complete episode (other arguments are refused). In real_time mode an episode whose simulated time ran
more than 5% slower than the wall clock, or that missed a decision, is invalid: listed, not counted.
The script starts robot_sim.launch under a master of its own (--port); --attach uses the nodes already
running under ROS_MASTER_URI instead (started with the same arguments).
--compare also runs snake_evaluate on the same episodes in one process and writes <stem>_comparison.csv
(steps, distance and the action sequence of each episode, side by side; with the planner also whether the
navigation counts are the same).
Exit status: 0 done, 2 bad arguments, 1 any other error.
"""
import argparse
import csv
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORKSPACE_SETUP = os.path.join(REPO, '.catkin_ws', 'devel', 'setup.bash')

EPISODE_COLUMNS = ['terrain', 'policy', 'episode', 'seed', 'reached_goal', 'failed', 'steps', 'reward', 'sim_time',
                   'wall_time', 'final_distance', 'collision_steps', 'result', 'late_decisions', 'missed_decisions',
                   'limited_commands', 'valid']
NAVIGATION_COUNTS = ['plans', 'fallback_actions', 'recoveries', 'grid_path_actions']
NAVIGATION_COLUMNS = ['terrain', 'policy', 'episode', 'seed'] + NAVIGATION_COUNTS
SUMMARY_COLUMNS = ['terrain', 'policy', 'episodes', 'successes', 'failures', 'efficiency', 'mean_reward',
                   'mean_steps', 'mean_success_steps', 'total_sim_time', 'total_wall_time', 'mean_collision_steps',
                   'invalid_episodes']
RUN_KEYS = ['terrain', 'episodes', 'seed', 'policy', 'checkpoint', 'task', 'map', 'faults', 'mode']
EPISODE_WALL_TIMEOUT = 600.0  # [s wall]: 100 actions take 10-40 s in lockstep, 100 s in real time
REAL_TIME_SLACK = 0.95        # simulated over wall time below this: the stand-in fell behind real time


def in_workspace():
    """Re-runs this script under the catkin workspace's environment (rospy, the package's messages) unless
    it runs there already."""
    try:
        import rospy  # noqa: F401
        import snake_ddqn.srv  # noqa: F401
        return
    except ImportError:
        if os.environ.get('SNAKE_DDQN_ROBOT_EVAL_ENV') == '1':
            raise
    if not os.path.exists(WORKSPACE_SETUP):
        sys.exit('robot_eval.py: no workspace at %s: run scripts/setup.sh first' % WORKSPACE_SETUP)
    env = dict(os.environ, SNAKE_DDQN_ROBOT_EVAL_ENV='1', PATH='/usr/bin:' + os.environ.get('PATH', ''))
    command = 'source "$0" && exec /usr/bin/python3 "$@"'
    os.execve('/bin/bash', ['/bin/bash', '-c', command, WORKSPACE_SETUP, os.path.abspath(__file__)] + sys.argv[1:],
              env)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--out', required=True)
    parser.add_argument('--terrain', default='mud')
    parser.add_argument('--episodes', type=int, default=50)
    parser.add_argument('--seed', type=int, default=2021)
    parser.add_argument('--policy', default='checkpoint', choices=['checkpoint', 'heuristic', 'avoider'])
    parser.add_argument('--checkpoint', default='')
    parser.add_argument('--task', default='paper', choices=['paper', 'obstacles'])
    parser.add_argument('--map', default='')
    parser.add_argument('--faults', default='')
    parser.add_argument('--mode', default='lockstep', choices=['lockstep', 'real_time'])
    parser.add_argument('--pose-timeout', type=float, default=None,
                        help="the controller's watchdog [s] (default robot.launch's, 0.5); with a pose latency L "
                             "the stand-in's reset leaves the stream silent for L, so it needs over 2 L")
    parser.add_argument('--overrides', default='',
                        help='a YAML file for both nodes and snake_evaluate, e.g. config/planner.yaml')
    parser.add_argument('--stem', default='')
    parser.add_argument('--compare', action='store_true')
    parser.add_argument('--port', type=int, default=11551)
    parser.add_argument('--attach', action='store_true')
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error("--episodes %d: expected a positive integer" % args.episodes)
    if args.map and args.task != 'obstacles':
        parser.error("--map '%s': a map needs --task obstacles" % args.map)
    if not args.checkpoint:
        args.checkpoint = os.path.join(REPO, 'models', 'obstacles.pt' if args.task == 'obstacles' else 'best.pt')
    for key in ('checkpoint', 'faults', 'overrides'):
        value = getattr(args, key)
        if value and not os.path.isfile(value):
            parser.error("--%s '%s': not a file" % (key, value))
        if value:
            setattr(args, key, os.path.abspath(value))
    args.stem = args.stem or args.terrain
    return args


def run_record(args):
    record = {key: str(getattr(args, key)) for key in RUN_KEYS}
    if args.pose_timeout is not None:
        record['pose_timeout'] = str(args.pose_timeout)  # only when set: earlier runs' records stay valid
    if args.overrides:
        record['overrides'] = args.overrides
    return record


def check_resume(run_file, record):
    """The episodes already written, if `run_file` records the same arguments; exits 2 on other ones."""
    if not os.path.exists(run_file):
        with open(run_file, 'w') as f:
            f.writelines('%s: "%s"\n' % (key, value) for key, value in record.items())
        return
    with open(run_file) as f:
        earlier = dict(line.rstrip('\n').split(': ', 1) for line in f if ': ' in line)
    earlier = {key: value.strip('"') for key, value in earlier.items()}
    if earlier != record:
        differing = [key for key in sorted(set(earlier) | set(record)) if earlier.get(key) != record.get(key)]
        print('robot_eval.py: %s holds a run with other arguments (%s); choose another --out or --stem'
              % (run_file, ', '.join('%s: %s, not %s' % (k, earlier.get(k), record.get(k)) for k in differing)),
              file=sys.stderr)
        sys.exit(2)


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def write_csv(path, columns, rows):
    partial = path + '.partial'
    with open(partial, 'w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
        f.flush()
        os.fsync(f.fileno())
    os.replace(partial, path)


def summarize(rows, terrain, policy):
    counted = [r for r in rows if r['valid'] == '1']
    n = len(counted)
    successes = [r for r in counted if r['reached_goal'] == '1']

    def mean(values):
        return sum(values) / len(values) if values else float('nan')
    return {
        'terrain': terrain, 'policy': policy, 'episodes': n, 'successes': len(successes),
        'failures': sum(r['failed'] == '1' for r in counted),
        'efficiency': '%g' % (len(successes) / n if n else float('nan')), 'mean_reward': '',
        'mean_steps': '%g' % mean([int(r['steps']) for r in counted]),
        'mean_success_steps': '%g' % mean([int(r['steps']) for r in successes]),
        'total_sim_time': '%g' % sum(float(r['sim_time']) for r in counted),
        'total_wall_time': '%g' % sum(float(r['wall_time']) for r in counted),
        'mean_collision_steps': '', 'invalid_episodes': len(rows) - n,
    }


class Launch:
    """robot_sim.launch under a master of its own on `port`; stopped (SIGINT, then SIGKILL) on close()."""

    def __init__(self, args, ros_home):
        launch_args = ['output:=log', 'policy:=' + args.policy, 'checkpoint:=' + args.checkpoint,
                       'task:=' + args.task, 'terrain:=' + args.terrain, 'mode:=' + args.mode]
        if args.map:
            launch_args.append('map:=' + args.map)
        if args.faults:
            launch_args.append('faults:=' + args.faults)
        if args.pose_timeout is not None:
            launch_args.append('pose_timeout:=%g' % args.pose_timeout)
        if args.overrides:
            launch_args.append('overrides:=' + args.overrides)
        os.makedirs(ros_home, exist_ok=True)
        self.log = open(os.path.join(ros_home, 'roslaunch.log'), 'w')
        self.process = subprocess.Popen(['roslaunch', '-p', str(args.port), 'snake_ddqn', 'robot_sim.launch'] +
                                        launch_args, stdout=self.log, stderr=subprocess.STDOUT,
                                        start_new_session=True)

    def alive(self):
        return self.process.poll() is None

    def close(self):
        if self.alive():
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.log.close()


def place_episode(reset, seed, index):
    """Episode `index` (0-based) of `seed` through the stand-in's ~reset_episode (`reset`, its proxy); returns
    the response once this node's ROS time (/clock) has reached the new episode's first stamp, and 50 ms more:
    the controller gets /clock and the poses on connections of its own, and a goal sent before them would
    start at the old episode's place."""
    import rospy
    placed = reset(seed, index)
    if placed.success:
        wait_wall(lambda: rospy.get_rostime() >= placed.stamp, 10.0)
        time.sleep(0.05)
    return placed


class Attached:
    """The nodes someone else started (--attach): always taken as alive, never stopped."""

    def alive(self):
        return True

    def close(self):
        pass


def wait_wall(predicate, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.01)
    return predicate()


class RosClient:
    """The reset service, the action client and the controller's status, in wall-time waits (under
    /use_sim_time the stand-in's clock moves only while commanded in lockstep)."""

    def __init__(self, launch):
        import actionlib
        import rospy
        from move_base_msgs.msg import MoveBaseAction
        from snake_ddqn.msg import RobotControllerStatus
        from snake_ddqn.srv import ResetEpisode
        self.rospy = rospy
        rospy.init_node('robot_eval', anonymous=True, disable_signals=True)
        if not wait_wall(lambda: launch.alive() and self.service_up(), 120.0):
            raise RuntimeError('robot_sim.launch did not come up (its log: ros_home/roslaunch.log)')
        self.reset = rospy.ServiceProxy('/snake_robot_sim/reset_episode', ResetEpisode)
        self.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        if not wait_wall(lambda: self.client.wait_for_server(rospy.Duration(0.1)), 60.0):
            raise RuntimeError('no move_base action server')
        self.statuses = []
        self.status_sub = rospy.Subscriber('controller/status', RobotControllerStatus, self.statuses.append,
                                           queue_size=1000)

    def service_up(self):
        try:
            self.rospy.wait_for_service('/snake_robot_sim/reset_episode', timeout=0.5)
            return True
        except self.rospy.ROSException:
            return False

    def episode(self, seed, index, launch):
        """Runs episode `index` (0-based) of `seed`: (reset response, final status, statuses, wall time, state)."""
        from actionlib_msgs.msg import GoalStatus
        from move_base_msgs.msg import MoveBaseGoal
        placed = place_episode(self.reset, seed, index)
        if not placed.success:
            raise RuntimeError('~reset_episode: ' + placed.message)
        # The status of the goal before this one may still be on its way: wait for its final state first.
        time.sleep(0.05)
        del self.statuses[:]
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.pose.position = placed.goal
        goal.target_pose.pose.orientation.w = 1.0
        start = time.monotonic()
        self.client.send_goal(goal)
        done = wait_wall(lambda: not launch.alive() or self.client.get_state() not in
                         (GoalStatus.PENDING, GoalStatus.ACTIVE), EPISODE_WALL_TIMEOUT)
        wall_time = time.monotonic() - start
        if not launch.alive():
            raise RuntimeError('robot_sim.launch ended during episode %d' % (index + 1))
        if not done:
            self.client.cancel_goal()
            raise RuntimeError('episode %d: no result within %.0f s of wall time' % (index + 1, EPISODE_WALL_TIMEOUT))
        # The final status is latched and sent with the result; wait for it to be in.
        wait_wall(lambda: self.statuses and self.statuses[-1].state != 'active', 5.0)
        return placed, list(self.statuses), wall_time, self.client.get_state(), self.client.get_goal_status_text()


def episode_row(args, index, seed_of_episode, statuses, wall_time, state, text):
    from actionlib_msgs.msg import GoalStatus
    final = statuses[-1] if statuses else None
    decisions = {}
    for status in statuses:
        if status.state == 'active' and status.actions > 0:
            decisions[status.actions] = status.last_action
    actions = [decisions.get(k, -1) for k in range(1, (final.actions if final else 0) + 1)]
    first = next((s for s in statuses if s.state == 'active' and s.actions == 1), None)
    # The first decision starts the first action; the final status comes at the decision after the last one.
    sim_time = (final.header.stamp - first.header.stamp).to_sec() if final and first else 0.0
    missed = final.missed_decisions if final else 0
    valid = True
    if args.mode == 'real_time':
        valid = missed == 0 and wall_time > 0 and sim_time >= REAL_TIME_SLACK * (wall_time - 1.0)
    reached = state == GoalStatus.SUCCEEDED
    row = {
        'terrain': args.terrain, 'policy': args.policy, 'episode': index + 1, 'seed': seed_of_episode,
        'reached_goal': int(reached), 'failed': '',
        'steps': final.actions if final else 0, 'reward': '', 'sim_time': '%g' % sim_time,
        'wall_time': '%g' % wall_time, 'final_distance': '%g' % (final.distance_to_goal if final else math.nan),
        'collision_steps': '', 'result': text, 'late_decisions': final.late_decisions if final else 0,
        'missed_decisions': missed, 'limited_commands': final.limited_commands if final else 0,
        'valid': int(valid),
    }
    return {key: str(value) for key, value in row.items()}, actions


def navigation_row(args, index, seed_of_episode, statuses):
    """The planner's counts of the episode (snake_evaluate's <stem>_navigation.csv columns), or None without it."""
    final = statuses[-1] if statuses else None
    if not final or not final.navigation:
        return None
    row = {'terrain': args.terrain, 'policy': args.policy, 'episode': str(index + 1), 'seed': str(seed_of_episode)}
    row.update({count: str(getattr(final, count)) for count in NAVIGATION_COUNTS})
    return row


def in_process(args, out_dir):
    """snake_evaluate's episodes of the same seed, terrain, policy and task: {episode: (row, actions)}."""
    import yaml
    command = ['rosrun', 'snake_ddqn', 'snake_evaluate', '--out', out_dir, '--terrain', args.terrain,
               '--policy', args.policy, '--checkpoint', args.checkpoint, '--episodes', str(args.episodes),
               '--seed', str(args.seed), '--paths', '--stem', args.stem]
    if args.task == 'obstacles':
        command += ['--overrides', os.path.join(REPO, 'config', 'tasks', 'obstacles.yaml')]
        if args.map:
            override = os.path.join(out_dir, 'map.yaml')
            os.makedirs(out_dir, exist_ok=True)
            with open(override, 'w') as f:
                f.write('task:\n  obstacles: %s\n' % args.map)
            command += ['--overrides', override]
    if args.overrides:
        command += ['--overrides', args.overrides]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    rows = read_rows(os.path.join(out_dir, args.policy, args.stem + '_episodes.csv'))
    with open(os.path.join(out_dir, args.policy, args.stem + '_paths.yaml')) as f:
        paths = yaml.safe_load(f)['episodes']
    navigation = {int(r['episode']): r for r in
                  read_rows(os.path.join(out_dir, args.policy, args.stem + '_navigation.csv'))}
    return {int(r['episode']): (r, [int(a) for a in p['actions']], navigation.get(int(r['episode'])))
            for r, p in zip(rows, paths)}


def compare(args, policy_dir, rows, actions_rows, navigation_rows):
    with tempfile.TemporaryDirectory() as scratch:
        reference = in_process(args, scratch)
    ros_actions = {int(r['episode']): r['actions'].split() for r in actions_rows}
    ros_navigation = {int(r['episode']): r for r in navigation_rows}
    lines = []
    for row in rows:
        episode = int(row['episode'])
        ref_row, ref_actions, ref_navigation = reference[episode]
        line = {
            'episode': episode, 'ros_reached': row['reached_goal'], 'in_process_reached': ref_row['reached_goal'],
            'ros_steps': row['steps'], 'in_process_steps': ref_row['steps'],
            'ros_final_distance': row['final_distance'], 'in_process_final_distance': ref_row['final_distance'],
            'same_actions': int(ros_actions.get(episode) == [str(a) for a in ref_actions]),
        }
        if ros_navigation or ref_navigation:
            ours = ros_navigation.get(episode)
            line['same_navigation'] = int(bool(ours and ref_navigation) and
                                          all(ours[k] == ref_navigation[k] for k in NAVIGATION_COUNTS))
        lines.append(line)
    write_csv(os.path.join(policy_dir, args.stem + '_comparison.csv'), list(lines[0].keys()), lines)
    ros_success = sum(int(line['ros_reached']) for line in lines)
    ref_success = sum(int(line['in_process_reached']) for line in lines)
    same = sum(line['same_actions'] for line in lines)
    ros_steps = sum(int(line['ros_steps']) for line in lines) / len(lines)
    ref_steps = sum(int(line['in_process_steps']) for line in lines) / len(lines)
    print('%s %s: over ROS %d/%d reached, mean steps %.2f; in one process %d/%d, mean steps %.2f; '
          'the same actions in %d of %d episodes' % (args.stem, args.policy, ros_success, len(lines), ros_steps,
                                                     ref_success, len(lines), ref_steps, same, len(lines)))
    if 'same_navigation' in lines[0]:
        print('%s %s: the same navigation counts (plans, fallbacks, recoveries, grid path) in %d of %d episodes'
              % (args.stem, args.policy, sum(line['same_navigation'] for line in lines), len(lines)))


def main(argv):
    args = parse_args(argv)
    in_workspace()
    policy_dir = os.path.join(os.path.abspath(args.out), args.policy)
    os.makedirs(policy_dir, exist_ok=True)
    check_resume(os.path.join(policy_dir, args.stem + '_run.yaml'), run_record(args))
    episodes_csv = os.path.join(policy_dir, args.stem + '_episodes.csv')
    actions_csv = os.path.join(policy_dir, args.stem + '_actions.csv')
    rows = read_rows(episodes_csv)
    actions_rows = read_rows(actions_csv)[:len(rows)]
    rows = rows[:len(actions_rows)]  # an episode counts once both of its rows are written
    navigation_csv = os.path.join(policy_dir, args.stem + '_navigation.csv')
    navigation_rows = [r for r in read_rows(navigation_csv) if int(r['episode']) <= len(rows)]
    if len(rows) < args.episodes:
        if args.attach:
            launch = Attached()
        else:
            os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % args.port
            os.environ['ROS_HOME'] = os.path.join(os.path.abspath(args.out), 'ros_home', args.policy, args.stem)
            launch = Launch(args, os.environ['ROS_HOME'])
        try:
            ros = RosClient(launch)
            for index in range(len(rows), args.episodes):
                placed, statuses, wall_time, state, text = ros.episode(args.seed, index, launch)
                row, actions = episode_row(args, index, placed.episode_seed, statuses, wall_time, state, text)
                rows.append(row)
                actions_rows.append({'episode': index + 1, 'actions': ' '.join(str(a) for a in actions)})
                write_csv(episodes_csv, EPISODE_COLUMNS, rows)
                write_csv(actions_csv, ['episode', 'actions'], actions_rows)
                navigation = navigation_row(args, index, placed.episode_seed, statuses)
                if navigation:
                    navigation_rows.append(navigation)
                    write_csv(navigation_csv, NAVIGATION_COLUMNS, navigation_rows)
                write_csv(os.path.join(policy_dir, args.stem + '_summary.csv'), SUMMARY_COLUMNS,
                          [summarize(rows, args.terrain, args.policy)])
                print('episode %d/%d: %s in %s actions, %.2f m from the goal, %.1f s wall%s'
                      % (index + 1, args.episodes, 'reached' if row['reached_goal'] == '1' else 'not reached', row['steps'],
                         float(row['final_distance']), wall_time, '' if row['valid'] == '1' else ' (invalid: behind real time)'),
                      flush=True)
        finally:
            launch.close()
    summary = summarize(rows, args.terrain, args.policy)
    write_csv(os.path.join(policy_dir, args.stem + '_summary.csv'), SUMMARY_COLUMNS, [summary])
    print('%s %s over ROS: %s/%s reached, mean steps %s, %s invalid' % (
        args.stem, args.policy, summary['successes'], summary['episodes'], summary['mean_steps'],
        summary['invalid_episodes']))
    if args.compare:
        compare(args, policy_dir, rows, actions_rows, navigation_rows)
    return 0


if __name__ == '__main__':
    try:
        sys.exit(main(sys.argv[1:]))
    except (RuntimeError, subprocess.CalledProcessError) as e:
        print('robot_eval.py: error: %s' % e, file=sys.stderr)
        sys.exit(1)
