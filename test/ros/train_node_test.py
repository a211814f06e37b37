#!/usr/bin/env python3
"""rostest checker of train_node: starts the node itself (after subscribing) with the tiny parameters that
train_node.test loaded into /train_tiny and /train_sigint."""
import math
import os
import shutil
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import Float64
from visualization_msgs.msg import MarkerArray

from snake_ddqn.msg import TrainingProgress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import Collector, NodeProcess, set_private_params  # noqa: E402

ARENA_HALF_LENGTH = 3.0  # config/task.yaml arena_length / 2 [m]
ARENA_HALF_WIDTH = 2.0   # arena_width / 2 [m]
MARGIN = 0.5             # the head may poke out a little while it turns at the edge [m]


class TrainNodeTest(unittest.TestCase):
    def setUp(self):
        self.output_dir = tempfile.mkdtemp(prefix='snake_ddqn_train_test_')
        self.collectors = {
            'pose': Collector('/snake/pose', PoseStamped),
            'beta': Collector('/snake/beta', Float64),
            'goal': Collector('/snake/goal', PointStamped),
            'markers': Collector('/snake/markers', MarkerArray),
            'progress': Collector('/training/progress', TrainingProgress),
        }

    def tearDown(self):
        for collector in self.collectors.values():
            collector.close()
        shutil.rmtree(self.output_dir, ignore_errors=True)

    def test_tiny_run_publishes_sane_values_and_writes_its_checkpoint(self):
        set_private_params('train_tiny', {'output_dir': self.output_dir})
        node = NodeProcess('train_node', 'train_tiny')
        code = node.wait(timeout=180)
        self.assertEqual(code, 0, 'train_node exit code %s; output:\n%s' % (code, node.output))
        time.sleep(0.5)  # the last messages in flight

        progress = self.collectors['progress'].snapshot()
        self.assertEqual([p.episode for p in progress], [1, 2, 3], node.output)
        previous_steps = 0
        for p in progress:
            self.assertEqual(p.terrain, 'default')
            self.assertGreaterEqual(p.episode_steps, 1)
            self.assertLessEqual(p.episode_steps, 4)
            self.assertEqual(p.total_steps, previous_steps + p.episode_steps)
            previous_steps = p.total_steps
            self.assertGreaterEqual(p.epsilon, 0.0)
            self.assertLessEqual(p.epsilon, 1.0)
            self.assertTrue(math.isfinite(p.episode_reward))
            self.assertEqual(p.rolling_window, min(p.episode, 2))
            self.assertGreaterEqual(p.wall_time, p.episode_wall_time)
            self.assertGreater(p.episode_sim_time, 0.0)
            self.assertFalse(p.interrupted)
        self.assertGreater(progress[-1].sim_time, progress[0].sim_time)

        poses = self.collectors['pose'].snapshot()
        self.assertGreater(len(poses), 0, 'no snake/pose')
        for pose in poses:
            self.assertEqual(pose.header.frame_id, 'world')
            p = pose.pose.position
            self.assertLessEqual(abs(p.x), ARENA_HALF_LENGTH + MARGIN, p)
            self.assertLessEqual(abs(p.y), ARENA_HALF_WIDTH + MARGIN, p)
            q = pose.pose.orientation
            self.assertAlmostEqual(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, places=6)

        betas = self.collectors['beta'].snapshot()
        self.assertGreater(len(betas), 0, 'no snake/beta')
        for beta in betas:
            self.assertTrue(-180.0 <= beta.data <= 180.0, beta.data)

        goals = self.collectors['goal'].snapshot()
        self.assertGreater(len(goals), 0, 'no snake/goal')
        for goal in goals:
            self.assertEqual(goal.header.frame_id, 'world')
            self.assertLessEqual(abs(goal.point.x), ARENA_HALF_LENGTH)
            self.assertLessEqual(abs(goal.point.y), ARENA_HALF_WIDTH)

        markers = self.collectors['markers'].snapshot()
        self.assertGreater(len(markers), 0, 'no snake/markers')
        namespaces = [m.ns for m in markers[-1].markers]
        self.assertEqual(namespaces.count('links'), 11)
        for ns in ('goal', 'goal_circle', 'arena'):
            self.assertIn(ns, namespaces)

        for name in ('latest.pt', 'episodes.csv'):
            self.assertTrue(os.path.isfile(os.path.join(self.output_dir, name)), name + ' not written')
        self.assertIn('parameters in effect', node.output)

    def test_sigint_stops_a_long_run_cleanly_after_writing_latest(self):
        set_private_params('train_sigint', {'output_dir': self.output_dir})
        node = NodeProcess('train_node', 'train_sigint')
        self.assertTrue(self.collectors['progress'].wait_for(1, timeout=120), 'no progress; output:\n' + node.output)
        latest = os.path.join(self.output_dir, 'latest.pt')
        # checkpoint_every is huge here: only the stop writes latest.pt.
        self.assertFalse(os.path.exists(latest))
        node.interrupt()
        code = node.wait(timeout=60)
        self.assertEqual(code, 0, 'exit code %s after SIGINT; output:\n%s' % (code, node.output))
        self.assertTrue(os.path.isfile(latest), 'latest.pt not written on SIGINT; output:\n' + node.output)
        self.assertIn('stopped on request', node.output)
        self.assertLess(len(self.collectors['progress'].snapshot()), 100000)


if __name__ == '__main__':
    rospy.init_node('train_node_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'train_node_wiring', TrainNodeTest)
