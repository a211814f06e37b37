#!/usr/bin/env python3
"""rostest checker: every wrong parameter of bad_params.test ends its node with a non-zero exit code and a
FATAL message naming the parameter, and the node never advertises or publishes anything."""
import os
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import Float64

from snake_ddqn.msg import EpisodeResult, TrainingProgress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import Collector, NodeProcess  # noqa: E402

# (node type, namespace loaded by bad_params.test, text the FATAL message must contain)
CASES = [
    ('train_node', 'bad_rate', 'publish_rate'),
    ('train_node', 'bad_type', 'batch_size'),
    ('train_node', 'bad_episodes_type', 'episodes'),
    ('train_node', 'bad_unknown', "did you mean 'training'"),
    ('train_node', 'bad_deep_unknown', 'time_stepp'),
    ('train_node', 'bad_terrain', 'lava'),
    ('train_node', 'bad_terrains_file', 'terrains_file'),
    ('train_node', 'bad_eval_param', '~training/episodes'),
    ('train_node', 'bad_gaits', 'transition_time'),
    ('evaluate_node', 'bad_checkpoint', 'checkpoint'),
    ('evaluate_node', 'bad_policy', 'policy'),
    ('evaluate_node', 'bad_eval_episodes', 'episodes'),
    ('evaluate_node', 'bad_resume_on_eval', 'resume'),
]
TOPICS = [
    ('/snake/pose', PoseStamped),
    ('/snake/beta', Float64),
    ('/snake/goal', PointStamped),
    ('/training/progress', TrainingProgress),
    ('/evaluation/episode', EpisodeResult),
]


class BadParamsTest(unittest.TestCase):
    def setUp(self):
        self.collectors = [Collector(topic, msg_type) for topic, msg_type in TOPICS]
        self.master = rosgraph.Master('/bad_params_test')

    def tearDown(self):
        for collector in self.collectors:
            collector.close()

    def publishers_of(self, node_name):
        publishers, _, _ = self.master.getSystemState()
        return [topic for topic, nodes in publishers if node_name in nodes]

    def advertised_while_running(self, node, timeout):
        """Topics the master saw `node` publish while it ran (polled), best effort for short-lived nodes."""
        advertised = set()
        deadline = time.time() + timeout
        while node.process.poll() is None and time.time() < deadline:
            advertised.update(self.publishers_of('/' + node.name))
            time.sleep(0.01)
        return advertised

    def test_every_wrong_parameter_fails_cleanly(self):
        for node_type, name, expected in CASES:
            node = NodeProcess(node_type, name)
            # roscpp itself advertises /rosout; the node's own topics must never appear.
            advertised = self.advertised_while_running(node, timeout=60) - {'/rosout'}
            code = node.wait(timeout=5)
            self.assertIsNotNone(code, '%s %s did not exit; output:\n%s' % (node_type, name, node.output))
            self.assertNotEqual(code, 0, '%s %s exited 0; output:\n%s' % (node_type, name, node.output))
            self.assertGreater(code, 0, '%s %s died of signal %d; output:\n%s' % (node_type, name, -code, node.output))
            self.assertIn('FATAL', node.output, node.output)
            self.assertIn(expected, node.output, '%s %s' % (node_type, name))
            self.assertEqual(advertised, set(), '%s %s advertised topics' % (node_type, name))
        rospy.sleep(0.5)
        for collector in self.collectors:
            self.assertEqual(collector.snapshot(), [], 'something was published on ' + collector.topic)


if __name__ == '__main__':
    rospy.init_node('bad_params_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'bad_params', BadParamsTest)
