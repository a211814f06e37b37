#!/usr/bin/env python3
"""rostest checker of the nodes' services (~pause, ~save_checkpoint) and of the latched evaluation/summary."""
import csv
import math
import os
import shutil
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from std_srvs.srv import SetBool, Trigger

from snake_ddqn.msg import EpisodeResult, EvaluationReport, SnakeState, TrainingProgress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import Collector, NodeProcess, set_private_params  # noqa: E402

PAUSE_S = 2.0  # how long a pause is watched [s wall]


class RunControlTest(unittest.TestCase):
    def setUp(self):
        self.output_dir = tempfile.mkdtemp(prefix='snake_ddqn_control_test_')

    def tearDown(self):
        shutil.rmtree(self.output_dir, ignore_errors=True)

    def service(self, name, srv_type):
        rospy.wait_for_service(name, timeout=60.0)
        return rospy.ServiceProxy(name, srv_type)

    def stop(self, node, *collectors):
        """Ctrl-C: the node ends cleanly."""
        node.interrupt()
        code = node.wait(timeout=60)
        self.assertEqual(code, 0, node.output)
        for collector in collectors:
            collector.close()

    def check_pause(self, node_name, collector, state):
        """~pause true: no new messages on `collector` or snake/state; ~pause false: they come again."""
        pause = self.service('/%s/pause' % node_name, SetBool)
        self.assertTrue(pause(True).success)
        time.sleep(0.5)  # the step in progress ends
        held, held_state = len(collector.snapshot()), len(state.snapshot())
        time.sleep(PAUSE_S)
        self.assertEqual(len(collector.snapshot()), held, 'messages while paused')
        self.assertEqual(len(state.snapshot()), held_state, 'snake/state while paused')
        self.assertEqual(pause(True).message, 'already paused')
        self.assertTrue(pause(False).success)
        self.assertTrue(collector.wait_for(held + 2, 60.0), 'no messages after resuming')
        return pause

    def start(self, node_type, name, topic, msg_type):
        """Starts `name` and waits for two messages on its main `topic`; returns it and the collectors."""
        main = Collector(topic, msg_type)
        state = Collector('/snake/state', SnakeState)
        set_private_params(name, {'output_dir': self.output_dir})
        node = NodeProcess(node_type, name)
        self.assertTrue(main.wait_for(2, 120.0), node.output)
        return node, main, state

    def test_training_pauses_resumes_and_saves_latest_now(self):
        node, progress, state = self.start('train_node', 'control_train', '/training/progress', TrainingProgress)
        pause = self.check_pause('control_train', progress, state)

        latest = os.path.join(self.output_dir, 'latest.pt')
        self.assertFalse(os.path.exists(latest), 'checkpoint_every is 100000: no latest.pt yet')
        save = self.service('/control_train/save_checkpoint', Trigger)
        answer = save()  # while training
        self.assertTrue(answer.success, answer.message)
        self.assertIn(latest, answer.message)
        self.assertTrue(os.path.isfile(latest))
        first = os.path.getmtime(latest)
        time.sleep(0.05)
        self.assertTrue(pause(True).success)
        answer = save()  # while paused
        self.assertTrue(answer.success, answer.message)
        self.assertGreaterEqual(os.path.getmtime(latest), first)
        self.assertTrue(pause(False).success)
        self.stop(node, progress, state)

    def test_evaluation_pauses_and_resumes(self):
        node, episodes, state = self.start('evaluate_node', 'control_eval', '/evaluation/episode', EpisodeResult)
        self.check_pause('control_eval', episodes, state)
        self.stop(node, episodes, state)

    def test_latched_summary_is_the_summary_csv_row(self):
        set_private_params('summary_eval', {'output_dir': self.output_dir})
        summaries = Collector('/evaluation/summary', EvaluationReport)
        episodes = Collector('/evaluation/episode', EpisodeResult)
        node = NodeProcess('evaluate_node', 'summary_eval')
        code = node.wait(timeout=120)
        self.assertEqual(code, 0, node.output)
        self.assertTrue(summaries.wait_for(1, 5.0), node.output)
        msg = summaries.snapshot()[0]
        path = os.path.join(self.output_dir, 'default_summary.csv')
        self.assertEqual(msg.summary_file, path)
        with open(path, newline='') as f:
            row = list(csv.DictReader(f))[0]
        self.assertEqual(msg.terrain, row['terrain'])
        self.assertEqual(msg.policy, 'heuristic')
        self.assertEqual(msg.episodes, 3)
        self.assertEqual(msg.episodes_requested, 3)
        self.assertEqual(msg.successes, int(row['successes']))
        self.assertEqual(msg.failures, int(row['failures']))
        for key in ('efficiency', 'mean_reward', 'mean_steps', 'total_sim_time', 'total_wall_time'):
            self.assertAlmostEqual(getattr(msg, key), float(row[key]), delta=1e-5 * max(1.0, abs(float(row[key]))))
        if row['mean_success_steps'] == 'nan':
            self.assertTrue(math.isnan(msg.mean_success_steps))
        self.assertEqual(msg.successes, sum(1 for e in episodes.snapshot() if e.reached_goal))
        summaries.close()
        episodes.close()


if __name__ == '__main__':
    rospy.init_node('run_control_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'run_control', RunControlTest, sys.argv)
