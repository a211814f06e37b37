#!/usr/bin/env python3
"""rostest checker of the simulated clock (~publish_clock, use_sim_time:=true)."""
import os
import shutil
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock

from snake_ddqn.msg import EpisodeResult, SnakeState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import ChildProcess, Collector, NodeProcess, set_private_params  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PHYSICS_STEP_S = 1.0 / 240.0


class SimClockTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='snake_ddqn_clock_test_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_1_clock_advances_with_the_simulation_and_never_goes_back(self):
        clock = Collector('/clock', Clock)
        episodes = Collector('/evaluation/episode', EpisodeResult)
        state = Collector('/snake/state', SnakeState)
        launch = ChildProcess(['roslaunch', 'snake_ddqn', 'evaluate.launch', 'use_sim_time:=true', 'policy:=heuristic',
                               'episodes:=3', 'publish_rate:=50.0', 'output_dir:=' + self.tmp,
                               'overrides:=' + os.path.join(HERE, 'tiny.yaml')])
        code = launch.wait(timeout=200)
        self.assertEqual(code, 0, launch.output)
        self.assertIn('process has finished cleanly', launch.output, launch.output)
        self.assertTrue(episodes.wait_for(3, 5.0), launch.output)
        time.sleep(0.5)
        self.assertTrue(rospy.get_param('/use_sim_time'))

        ticks = [m.clock.to_sec() for m in clock.snapshot()]
        self.assertGreater(len(ticks), 10, 'too few /clock messages')
        self.assertTrue(all(b >= a for a, b in zip(ticks, ticks[1:])), 'the clock went back')
        # Cumulative over the three episodes (each restarts the world's own time at 0).
        simulated = sum(m.sim_time for m in episodes.snapshot())
        self.assertAlmostEqual(ticks[-1], simulated, delta=3 * PHYSICS_STEP_S)
        self.assertGreater(ticks[-1], max(m.sim_time for m in episodes.snapshot()) + PHYSICS_STEP_S)
        # Stamps follow the simulated clock, not the wall clock.
        stamps = [m.header.stamp.to_sec() for m in state.snapshot()]
        self.assertGreater(len(stamps), 0, 'no snake/state')
        self.assertTrue(all(0.0 < s <= ticks[-1] + 1e-9 for s in stamps), stamps)
        for m in episodes.snapshot():
            self.assertLessEqual(m.header.stamp.to_sec(), ticks[-1] + 1e-9)
        for c in (clock, episodes, state):
            c.close()

    def test_2_a_second_clock_source_is_refused(self):
        other = rospy.Publisher('/clock', Clock, queue_size=1)
        time.sleep(0.5)  # registered with the master
        set_private_params('clock_second', {'output_dir': self.tmp})
        node = NodeProcess('evaluate_node', 'clock_second')
        code = node.wait(timeout=120)
        other.unregister()
        self.assertEqual(code, 2, node.output)
        self.assertIn('already publishes /clock', node.output)
        self.assertIn('~publish_clock', node.output.replace('/clock_second/publish_clock', '~publish_clock'))


if __name__ == '__main__':
    rospy.init_node('sim_clock_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'sim_clock', SimClockTest, sys.argv)
