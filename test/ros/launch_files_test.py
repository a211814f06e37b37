#!/usr/bin/env python3
"""rostest checker of the shipped launch files: runs `roslaunch snake_ddqn <file>.launch` itself (after
subscribing; the tiny overrides make the node wait for that subscriber) against the test's master."""
import csv
import os
import shutil
import sys
import tempfile
import unittest

import rospy
import rostest

from sensor_msgs.msg import JointState, LaserScan
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from snake_ddqn.msg import EpisodeResult, SnakeState, TrainingProgress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import ChildProcess, Collector  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# evaluate.launch keeps the shipped network (models/best.pt): only short episodes.
EVALUATE_OVERRIDES = 'wait_for_subscribers: 20.0\ntraining: {max_episode_steps: 4}\n'


class LaunchFilesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='snake_ddqn_launch_test_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def roslaunch(self, launch_file, args, env=None):
        launch = ChildProcess(['roslaunch', 'snake_ddqn', launch_file] + args, env)
        code = launch.wait(timeout=200)
        self.assertEqual(code, 0, 'roslaunch %s exit code %s; output:\n%s' % (launch_file, code, launch.output))
        # roslaunch itself ends with 0 when a required node dies: the node's own exit is in its report.
        self.assertIn('process has finished cleanly', launch.output, launch.output)
        return launch

    def test_train_launch(self):
        output_dir = os.path.join(self.tmp, 'train')
        progress = Collector('/training/progress', TrainingProgress)
        self.roslaunch('train.launch', ['output_dir:=' + output_dir, 'overrides:=' + os.path.join(HERE, 'tiny.yaml')])
        progress.wait_for(3, 5.0)
        self.assertEqual([m.episode for m in progress.snapshot()], [1, 2, 3])  # tiny.yaml: 3 episodes
        for name in ('best.pt', 'latest.pt', 'episodes.csv'):
            self.assertTrue(os.path.isfile(os.path.join(output_dir, name)), name)
        progress.close()

    def test_evaluate_launch_defaults(self):
        ros_home = os.path.join(self.tmp, 'ros_home')
        overrides = os.path.join(self.tmp, 'evaluate.yaml')
        with open(overrides, 'w') as f:
            f.write(EVALUATE_OVERRIDES)
        episodes = Collector('/evaluation/episode', EpisodeResult)
        self.roslaunch('evaluate.launch', ['episodes:=2', 'overrides:=' + overrides], {'ROS_HOME': ros_home})
        episodes.wait_for(2, 5.0)
        self.assertEqual([m.episode for m in episodes.snapshot()], [1, 2])
        # The defaults: the shipped policy on mud, the CSV files under $ROS_HOME/snake_ddqn.
        output_dir = os.path.join(ros_home, 'snake_ddqn', 'eval', 'checkpoint')
        for name in ('mud_episodes.csv', 'mud_summary.csv'):
            self.assertTrue(os.path.isfile(os.path.join(output_dir, name)), name)
        episodes.close()

    def test_evaluate_launch_obstacles(self):
        """task:=obstacles map:=wall_gap: the wall in RViz's markers, the head's range sensor on /snake/scan in
        scan_link (the nose, horizontal) with the wall straight ahead, and the TF to that frame."""
        overrides = os.path.join(self.tmp, 'obstacles.yaml')
        with open(overrides, 'w') as f:
            f.write('wait_for_subscribers: 20.0\ntraining: {max_episode_steps: 2}\n')
        scans = Collector('/snake/scan', LaserScan)
        markers = Collector('/snake/markers', MarkerArray)
        tf = Collector('/tf', TFMessage)
        episodes = Collector('/evaluation/episode', EpisodeResult)
        self.roslaunch('evaluate.launch', ['task:=obstacles', 'map:=wall_gap', 'policy:=avoider', 'episodes:=1',
                                           'publish_rate:=20.0', 'real_time_factor:=1.0', 'overrides:=' + overrides,
                                           'output_dir:=' + os.path.join(self.tmp, 'obstacles')])
        episodes.wait_for(1, 5.0)
        self.assertGreater(len(scans.snapshot()), 0, 'no /snake/scan')
        scan = scans.snapshot()[0]
        self.assertEqual(scan.header.frame_id, 'scan_link')
        self.assertEqual(len(scan.ranges), 121)  # config/task.yaml: 121 rays all around
        self.assertAlmostEqual(scan.angle_min, -3.14159265, places=5)
        self.assertAlmostEqual(scan.angle_increment, 3.14159265 / 60, places=5)
        self.assertAlmostEqual(scan.range_max, 2.0, places=5)
        # wall_gap: the snake starts 1.8 m before the wall (its nose 1.75 m), jittered by up to 0.1 m.
        self.assertTrue(1.5 < scan.ranges[60] < 2.0, scan.ranges[60])
        self.assertTrue(any(r == float('inf') for r in scan.ranges), 'behind the snake nothing is in range')
        obstacle_markers = [m for msg in markers.snapshot() for m in msg.markers if m.ns == 'obstacles']
        self.assertEqual(sorted(set(m.id for m in obstacle_markers)), list(range(6)))  # the wall's two boxes, the arena's four
        pairs = set((t.header.frame_id, t.child_frame_id) for msg in tf.snapshot() for t in msg.transforms)
        self.assertIn(('odom', 'scan_link'), pairs, sorted(pairs))
        with open(os.path.join(self.tmp, 'obstacles', 'mud_summary.csv'), newline='') as f:
            self.assertIn('mean_collision_steps', list(csv.DictReader(f))[0])
        for collector in (scans, markers, tf, episodes):
            collector.close()

    def test_evaluate_all_frames(self):
        """Five snakes, five TF trees: <terrain>/odom -> <terrain>/base_link -> <terrain>/link_1..10 (the links
        from robot_state_publisher), 10 joints on each joint_states, a stamped state in radians."""
        terrains = ['concrete', 'default', 'metallic', 'mud', 'wooden']
        overrides = os.path.join(self.tmp, 'evaluate_all.yaml')
        with open(overrides, 'w') as f:
            f.write('training: {max_episode_steps: 2}\n')
        tf = Collector('/tf', TFMessage)
        joints = Collector('/mud/joint_states', JointState)
        state = Collector('/mud/snake/state', SnakeState)
        self.roslaunch('evaluate_all.launch', ['policy:=heuristic', 'episodes:=1', 'publish_rate:=20.0', 'real_time_factor:=1.0',
                                               'overrides:=' + overrides, 'output_dir:=' + os.path.join(self.tmp, 'all')])
        pairs = set()
        for msg in tf.snapshot():
            for t in msg.transforms:
                pairs.add((t.header.frame_id, t.child_frame_id))
        for terrain in terrains:
            self.assertIn((terrain + '/odom', terrain + '/base_link'), pairs, sorted(pairs))
            for k in range(1, 11):
                parent = terrain + ('/base_link' if k == 1 else '/link_%d' % (k - 1))
                self.assertIn((parent, terrain + '/link_%d' % k), pairs, sorted(pairs))
        self.assertFalse(any(p in ('odom', 'world') for p, _ in pairs), sorted(pairs))
        self.assertGreater(len(joints.snapshot()), 0, 'no /mud/joint_states')
        for msg in joints.snapshot():
            self.assertEqual(msg.name, ['joint_%d' % k for k in range(1, 11)])
            self.assertEqual(len(msg.position), 10)
            self.assertTrue(all(abs(q) <= 1.2 + 0.05 for q in msg.position), msg.position)
        self.assertGreater(len(state.snapshot()), 0, 'no /mud/snake/state')
        for msg in state.snapshot():
            self.assertEqual(msg.header.frame_id, 'mud/odom')
            self.assertLessEqual(abs(msg.beta), 3.14159266)
            self.assertLessEqual(msg.state_bin, 120)
            self.assertLessEqual(msg.last_action, 2)
            self.assertGreaterEqual(msg.distance_to_goal, 0.0)
        for collector in (tf, joints, state):
            collector.close()
        # The table node took each terrain's row from its latched evaluation/summary: the CSV rows again.
        output_dir = os.path.join(self.tmp, 'all')
        with open(os.path.join(output_dir, 'table.csv'), newline='') as f:
            table = list(csv.DictReader(f))
        self.assertEqual([row['terrain'] for row in table], terrains)
        for row in table:
            with open(os.path.join(output_dir, '%s_summary.csv' % row['terrain']), newline='') as f:
                self.assertEqual(row, list(csv.DictReader(f))[0])


if __name__ == '__main__':
    rospy.init_node('launch_files_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'launch_files', LaunchFilesTest, sys.argv)
