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
            self.assertEqual(pose.header.frame_id, 'odom')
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
            self.assertEqual(goal.header.frame_id, 'odom')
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


    def rows(self, name):
        with open(os.path.join(self.output_dir, name)) as f:
            return f.read().splitlines()[1:]

    def test_sigterm_stops_a_long_run_cleanly_after_writing_latest(self):
        set_private_params('train_sigint', {'output_dir': self.output_dir})
        node = NodeProcess('train_node', 'train_sigint')
        self.assertTrue(self.collectors['progress'].wait_for(1, timeout=120), 'no progress; output:\n' + node.output)
        node.terminate()
        code = node.wait(timeout=60)
        self.assertEqual(code, 0, 'exit code %s after SIGTERM; output:\n%s' % (code, node.output))
        self.assertTrue(os.path.isfile(os.path.join(self.output_dir, 'latest.pt')), node.output)
        self.assertIn('stopped on request', node.output)

    def test_an_existing_run_is_refused_and_resume_continues_it(self):
        set_private_params('train_tiny', {'output_dir': self.output_dir, 'resume': False})
        first = NodeProcess('train_node', 'train_tiny')
        self.assertEqual(first.wait(timeout=180), 0, first.output)
        before = {name: open(os.path.join(self.output_dir, name), 'rb').read()
                  for name in ('latest.pt', 'best.pt', 'episodes.csv')}

        # Again without ~resume: refused at start-up, nothing published, nothing touched.
        again = NodeProcess('train_node', 'train_tiny')
        code = again.wait(timeout=60)
        self.assertEqual(code, 2, again.output)  # bad input (snake_ddqn/common/exit_codes.h)
        self.assertIn('FATAL', again.output)
        self.assertIn('already holds a run', again.output)
        self.assertIn('resume', again.output)
        for name, data in before.items():
            self.assertEqual(open(os.path.join(self.output_dir, name), 'rb').read(), data, name + ' changed')

        # ~resume: true (launch argument resume:=true) and more episodes: continues from latest.pt.
        set_private_params('train_tiny', {'resume': True, 'training/episodes': 5})
        try:
            resumed = NodeProcess('train_node', 'train_tiny')
            code = resumed.wait(timeout=180)
        finally:
            set_private_params('train_tiny', {'resume': False, 'training/episodes': 3})
        self.assertEqual(code, 0, resumed.output)
        self.assertIn('resumed from %s/latest.pt: 3 episodes' % self.output_dir, resumed.output)
        self.assertEqual([r.split(',')[0] for r in self.rows('episodes.csv')], ['1', '2', '3', '4', '5'])
        episodes = [p.episode for p in self.collectors['progress'].snapshot()]
        self.assertEqual(episodes[-2:], [4, 5], resumed.output)

    def test_kill_9_then_resume_continues_from_the_last_checkpoint(self):
        # A few kills of the real node (scripts and the gtest test_crash_resume do many more, ROS-free).
        set_private_params('train_kill', {'output_dir': self.output_dir, 'resume': False})
        try:
            self.kill_and_resume()
        finally:
            set_private_params('train_kill', {'resume': False})

    def kill_and_resume(self):
        last_episode = 0
        for kill in range(3):
            node = NodeProcess('train_node', 'train_kill')
            progress = self.collectors['progress']
            self.assertTrue(progress.wait_for(len(progress.snapshot()) + 1, timeout=120), node.output)
            time.sleep(0.2 * kill)
            node.process.kill()
            node.wait(timeout=30)
            # The logs hold every episode of latest.pt; resuming drops any later rows and repeats them.
            rows = self.rows('episodes.csv')
            self.assertGreaterEqual(len(rows), last_episode)
            set_private_params('train_kill', {'resume': True})
            last_episode = len(rows)
        node = NodeProcess('train_node', 'train_kill')
        self.assertTrue(self.collectors['progress'].wait_for(len(self.collectors['progress'].snapshot()) + 1,
                                                             timeout=120), node.output)
        node.interrupt()
        self.assertEqual(node.wait(timeout=60), 0, node.output)
        self.assertIn('resumed from', node.output)
        numbers = [int(r.split(',')[0]) for r in self.rows('episodes.csv')]
        self.assertEqual(numbers, list(range(1, len(numbers) + 1)), 'episodes.csv rows not 1..N: %s' % numbers)


if __name__ == '__main__':
    rospy.init_node('train_node_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'train_node_wiring', TrainNodeTest)
