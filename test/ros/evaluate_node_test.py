#!/usr/bin/env python3
"""rostest checker of evaluate_node: starts the nodes itself (after subscribing) with the parameters that
evaluate_node.test loaded into /eval_*."""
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
from nav_msgs.msg import OccupancyGrid, Path
from std_msgs.msg import Float64

from snake_ddqn.msg import EpisodeResult

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import Collector, NodeProcess, set_private_params  # noqa: E402

MAX_EPISODE_STEPS = 4  # tiny.yaml


def read_csv(path):
    with open(path, newline='') as f:
        return list(csv.DictReader(f))


class EvaluateNodeTest(unittest.TestCase):
    def setUp(self):
        self.output_dir = tempfile.mkdtemp(prefix='snake_ddqn_eval_test_')
        self.episodes = Collector('/evaluation/episode', EpisodeResult)
        self.beta = Collector('/snake/beta', Float64)

    def tearDown(self):
        self.episodes.close()
        self.beta.close()
        shutil.rmtree(self.output_dir, ignore_errors=True)

    def evaluate(self, name, policy, episodes, extra_params=None):
        params = {'output_dir': self.output_dir}
        params.update(extra_params or {})
        set_private_params(name, params)
        node = NodeProcess('evaluate_node', name)
        code = node.wait(timeout=120)
        self.assertEqual(code, 0, '%s exit code %s; output:\n%s' % (name, code, node.output))
        time.sleep(0.5)  # the last messages in flight

        results = self.episodes.snapshot()
        self.assertEqual([r.episode for r in results], list(range(1, episodes + 1)), node.output)
        for r in results:
            self.assertEqual(r.terrain, 'default')
            self.assertEqual(r.policy, policy)
            self.assertGreaterEqual(r.steps, 1)
            self.assertLessEqual(r.steps, MAX_EPISODE_STEPS)
            self.assertTrue(math.isfinite(r.reward))
            self.assertGreater(r.sim_time, 0.0)
            self.assertGreaterEqual(r.wall_time, 0.0)
            self.assertGreaterEqual(r.final_distance, 0.0)
            if r.reached_goal:
                self.assertLessEqual(r.final_distance, 1.0)

        rows = read_csv(os.path.join(self.output_dir, 'default_episodes.csv'))
        self.assertEqual(len(rows), episodes)
        for row, r in zip(rows, results):
            self.assertEqual(int(row['episode']), r.episode)
            self.assertEqual(int(row['steps']), r.steps)
            self.assertEqual(int(row['reached_goal']), int(r.reached_goal))
            self.assertEqual(row['policy'], policy)
        summary = read_csv(os.path.join(self.output_dir, 'default_summary.csv'))
        self.assertEqual(len(summary), 1)
        self.assertEqual(int(summary[0]['episodes']), episodes)
        successes = sum(1 for r in results if r.reached_goal)
        self.assertEqual(int(summary[0]['successes']), successes)
        self.assertAlmostEqual(float(summary[0]['efficiency']), successes / float(episodes), places=5)
        self.assertAlmostEqual(float(summary[0]['mean_steps']), sum(r.steps for r in results) / float(episodes),
                               places=4)
        self.assertGreater(len(self.beta.snapshot()), 0, 'no snake/beta')
        return results

    def test_heuristic_writes_its_csv_and_publishes_one_result_per_episode(self):
        results = self.evaluate('eval_heuristic', 'heuristic', 3)
        # The seeds of the episodes depend only on ~seed: the same starts for every policy.
        self.assertEqual(len(set(r.seed for r in results)), 3)

    def test_with_the_planner_the_map_and_the_plan_follow_every_action(self):
        map_collector = Collector('/snake/map', OccupancyGrid)
        plan_collector = Collector('/snake/plan', Path)
        try:
            results = self.evaluate('eval_planner', 'heuristic', 2)
            maps, plans = map_collector.snapshot(), plan_collector.snapshot()
        finally:
            map_collector.close()
            plan_collector.close()
        steps = sum(r.steps for r in results)
        self.assertEqual(len(maps), steps)  # one per action, none before the first episode, none twice
        self.assertEqual(len(plans), steps)
        for grid, plan in zip(maps, plans):
            self.assertEqual(grid.header.frame_id, 'odom')
            self.assertEqual(plan.header.frame_id, 'odom')
            self.assertEqual(grid.header.stamp, plan.header.stamp)
            self.assertEqual((grid.info.width, grid.info.height), (160, 120))  # config/navigation.yaml: 8 x 6 m
            self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
            self.assertGreater(len(plan.poses), 2)
        self.assertTrue(all(a.header.stamp < b.header.stamp for a, b in zip(maps, maps[1:])))
        # dead_end_line's arms (x in [-0.4, 0.9], y = +-0.7) are within the sensor's 2 m of the start (-1.8, 0).
        grid = maps[-1]
        occupied = [(grid.info.origin.position.x + (i % grid.info.width + 0.5) * 0.05,
                     grid.info.origin.position.y + (i // grid.info.width + 0.5) * 0.05)
                    for i, v in enumerate(grid.data) if v >= 65]
        self.assertTrue(any(-0.45 <= x <= 0.95 and 0.6 <= abs(y) <= 0.8 for x, y in occupied), occupied[:20])
        self.assertTrue(all(-0.45 <= x <= 1.05 and abs(y) <= 0.8 for x, y in occupied
                            if abs(x) < 2.9 and abs(y) < 1.9), 'an occupied cell off the U')

    def test_random_policy(self):
        self.evaluate('eval_random', 'random', 2)

    def test_sigint_ends_between_steps_and_still_writes_the_csv(self):
        set_private_params('eval_sigint', {'output_dir': self.output_dir})
        node = NodeProcess('evaluate_node', 'eval_sigint')
        self.assertTrue(self.episodes.wait_for(2, timeout=60), 'no episodes; output:\n' + node.output)
        node.interrupt()
        code = node.wait(timeout=30)
        self.assertEqual(code, 0, 'exit code %s after SIGINT; output:\n%s' % (code, node.output))
        time.sleep(0.5)
        published = len(self.episodes.snapshot())
        rows = read_csv(os.path.join(self.output_dir, 'default_episodes.csv'))
        self.assertEqual(len(rows), published)  # complete episodes only, all of them published
        summary = read_csv(os.path.join(self.output_dir, 'default_summary.csv'))
        self.assertEqual(int(summary[0]['episodes']), published)
        self.assertIn('stopped on request', node.output)

    def test_greedy_checkpoint_of_a_tiny_training_run(self):
        train_dir = os.path.join(self.output_dir, 'train')
        set_private_params('eval_train', {'output_dir': train_dir})
        trainer = NodeProcess('train_node', 'eval_train')
        code = trainer.wait(timeout=180)
        self.assertEqual(code, 0, 'train_node exit code %s; output:\n%s' % (code, trainer.output))
        checkpoint = os.path.join(train_dir, 'best.pt')
        self.assertTrue(os.path.isfile(checkpoint), trainer.output)
        self.evaluate('eval_checkpoint', 'checkpoint', 2, {'checkpoint': checkpoint})


if __name__ == '__main__':
    rospy.init_node('evaluate_node_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'evaluate_node_wiring', EvaluateNodeTest)
