#!/usr/bin/env python3
"""rostest checker: every wrong parameter of bad_params.test ends its node with exit code 2 (bad input, the
convention of every program of the package) and a FATAL message naming the parameter, and the node never
advertises or publishes anything."""
import os
import random
import shutil
import sys
import tempfile
import time
import unittest

import rosgraph
import roslib.packages
import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import Float64

from snake_ddqn.msg import EpisodeResult, TrainingProgress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import Collector, NodeProcess, set_private_params  # noqa: E402

EXIT_BAD_INPUT = 2  # snake_ddqn/common/exit_codes.h: kExitBadInput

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
    ('train_node', 'bad_contradictory', 'min_replay_size'),
    ('evaluate_node', 'bad_checkpoint', 'checkpoint'),
    ('evaluate_node', 'bad_policy', 'policy'),
    ('evaluate_node', 'bad_eval_episodes', 'episodes'),
    ('evaluate_node', 'bad_resume_on_eval', 'resume'),
    ('snake_controller', 'bad_goal_tolerance', "key 'goal_tolerance': 0.5 m, expected at least the goal_radius"),
    ('snake_controller', 'bad_joint_map', "key 'joint_names': 3 names"),
    ('snake_controller', 'bad_joint_sign', "key 'joint_signs': entry 1 is 0.5"),
    ('snake_controller', 'bad_obstacle_model', 'checkpoint'),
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

    def expect_clean_failure(self, node_type, name, expected):
        node = NodeProcess(node_type, name)
        # roscpp itself advertises /rosout; the node's own topics must never appear.
        advertised = self.advertised_while_running(node, timeout=60) - {'/rosout'}
        code = node.wait(timeout=5)
        self.assertIsNotNone(code, '%s %s did not exit; output:\n%s' % (node_type, name, node.output))
        self.assertNotEqual(code, 0, '%s %s exited 0; output:\n%s' % (node_type, name, node.output))
        self.assertGreater(code, 0, '%s %s died of signal %d; output:\n%s' % (node_type, name, -code, node.output))
        self.assertEqual(code, EXIT_BAD_INPUT, '%s %s: exit code %d; output:\n%s' % (node_type, name, code, node.output))
        self.assertIn('FATAL', node.output, node.output)
        fatal = [line for line in node.output.splitlines() if 'FATAL' in line]
        self.assertEqual(len(fatal), 1, node.output)  # one message, naming everything
        for part in expected if isinstance(expected, list) else [expected]:
            self.assertIn(part, fatal[0], '%s %s: %s' % (node_type, name, node.output))
        self.assertEqual(advertised, set(), '%s %s advertised topics' % (node_type, name))

    def expect_nothing_published(self):
        rospy.sleep(0.5)
        for collector in self.collectors:
            self.assertEqual(collector.snapshot(), [], 'something was published on ' + collector.topic)

    def test_every_wrong_parameter_fails_cleanly(self):
        for node_type, name, expected in CASES:
            self.expect_clean_failure(node_type, name, expected)
        self.expect_nothing_published()

    def test_bad_files_and_directories_fail_cleanly(self):
        """Empty, malformed and huge config files, a config_dir with a broken ddqn.yaml, a run directory that
        already holds a run, an unwritable one, corrupt checkpoints: one FATAL naming the file, exit 2 (bad
        input)."""
        tmp = tempfile.mkdtemp(prefix='snake_ddqn_bad_files_')
        try:
            def write(name, data):
                path = os.path.join(tmp, name)
                with open(path, 'wb') as f:
                    f.write(data)
                return path
            empty = write('empty.yaml', b'')
            malformed = write('malformed.yaml', b'terrains:\n  mud: {friction: 0.5\n')
            huge = write('huge.yaml', b'terrains: {}\n')
            os.truncate(huge, 50 << 20)  # 50 MB, sparse
            config_dir = os.path.join(tmp, 'config')
            shutil.copytree(os.path.join(roslib.packages.get_pkg_dir('snake_ddqn'), 'config'), config_dir)
            broken_ddqn = os.path.join(config_dir, 'ddqn.yaml')  # edited by hand: a word for a number
            with open(broken_ddqn) as f:
                text = f.read()
            with open(broken_ddqn, 'w') as f:
                f.write(text.replace('gamma: 0.98', 'gamma: ninety-eight', 1))
            existing = os.path.join(tmp, 'existing_run')
            os.makedirs(existing)
            write('existing_run/episodes.csv', b'episode,total_steps\n1,4\n')
            rng = random.Random(3)
            noise = write('noise.pt', bytes(rng.randrange(256) for _ in range(100000)))
            truncated = write('truncated.pt', b'SNAKE_DDQN_CHECKPOINT 1\narch 6 121 32 2 2 64 3\n'
                              b'payload 5960050 fnv1a64 3703ed474af98d1c\nPK\x03\x04')
            corrupt_run = os.path.join(tmp, 'corrupt_run')
            os.makedirs(corrupt_run)
            write('corrupt_run/latest.pt', b'\x00' * 1000)
            cases = [
                ('train_node', {'terrains_file': empty}, [empty, 'the file is empty']),
                ('train_node', {'terrains_file': malformed}, [malformed, 'malformed YAML at line']),
                ('train_node', {'terrains_file': huge}, [huge, '52428800 bytes', 'at most']),
                ('evaluate_node', {'policy': 'heuristic', 'config_dir': config_dir},
                 [broken_ddqn, "'gamma'", "'ninety-eight'", 'a number in [0, 1]']),
                ('train_node', {'output_dir': existing}, [existing, 'already holds a run (episodes.csv)', 'resume']),
                ('train_node', {'output_dir': '/proc/self'}, ['output_dir', 'writable directory']),
                ('train_node', {'output_dir': corrupt_run, 'resume': True},
                 [corrupt_run + '/latest.pt', 'not a snake_ddqn checkpoint']),
                ('evaluate_node', {'policy': 'heuristic', 'output_dir': '/proc/self/eval'},
                 ['output_dir', '/proc/self/eval', 'cannot create']),
                ('evaluate_node', {'policy': 'checkpoint', 'checkpoint': noise}, [noise, 'not a snake_ddqn checkpoint']),
                ('evaluate_node', {'policy': 'checkpoint', 'checkpoint': truncated}, [truncated, 'truncated']),
            ]
            for i, (node_type, params, expected) in enumerate(cases):
                name = 'bad_file_%d' % i
                set_private_params(name, params)
                start = time.time()
                self.expect_clean_failure(node_type, name, expected)
                self.assertLess(time.time() - start, 30.0, '%s %s' % (node_type, params))
            self.expect_nothing_published()
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    rospy.init_node('bad_params_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'bad_params', BadParamsTest)
