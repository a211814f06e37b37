#!/usr/bin/env python3
"""rostest checker of snake_controller steering by the plan (robot_nav.test): one evaluation episode of the
obstacle model on dead_end_line through ~reset_episode and move_base, with snake/map, snake/plan and
controller/status recorded. Every wait is in wall time (the stand-in's clock moves only while commanded)."""
import argparse
import math
import os
import sys
import tempfile
import unittest

import actionlib
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Path

from snake_ddqn.msg import RobotControllerStatus
from snake_ddqn.srv import ResetEpisode

PACKAGE = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..')
sys.path.insert(0, os.path.join(PACKAGE, 'scripts'))
from robot_eval import in_process, place_episode, wait_wall  # noqa: E402  (the evaluation script's, one place)

WALL_TIMEOUT = 150.0  # [s wall] for an episode of at most 100 actions in lockstep
SEED = 2021           # Table II's evaluation seed
EPISODE = 0           # 0-based
OCCUPIED = 65         # [%]: log-odds above 0.6, a cell hit at least once more than it was passed


def config(name):
    with open(os.path.join(PACKAGE, 'config', name)) as f:
        return yaml.safe_load(f)


def near_box(x, y, box, margin):
    """True when (x, y) [m] lies within `margin` [m] of the box obstacle `box` (its own frame, turned by yaw)."""
    c, s = math.cos(box['yaw']), math.sin(box['yaw'])
    dx, dy = x - box['x'], y - box['y']
    u, v = c * dx + s * dy, -s * dx + c * dy
    return abs(u) <= box['length'] / 2 + margin and abs(v) <= box['width'] / 2 + margin


class RobotNavTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('robot_nav_test')
        rospy.wait_for_service('/snake_robot_sim/reset_episode', timeout=60.0)
        cls.reset = rospy.ServiceProxy('/snake_robot_sim/reset_episode', ResetEpisode)
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert wait_wall(lambda: cls.client.wait_for_server(rospy.Duration(0.1)), 60.0), 'no move_base action server'
        cls.statuses, cls.maps, cls.plans = [], [], []
        rospy.Subscriber('controller/status', RobotControllerStatus, cls.statuses.append, queue_size=1000)
        rospy.Subscriber('snake/map', OccupancyGrid, cls.maps.append, queue_size=1000)
        rospy.Subscriber('snake/plan', Path, cls.plans.append, queue_size=1000)
        wait_wall(lambda: False, 0.5)  # let the subscriptions connect
        # The episode, once for every test below.
        cls.placed = place_episode(cls.reset, SEED, EPISODE)
        assert cls.placed.success, cls.placed.message
        wait_wall(lambda: False, 0.05)
        del cls.statuses[:], cls.maps[:], cls.plans[:]  # the latched ones of before the goal
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.pose.position = cls.placed.goal
        goal.target_pose.pose.orientation.w = 1.0
        cls.client.send_goal(goal)
        assert wait_wall(lambda: cls.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                         WALL_TIMEOUT), 'no result'
        wait_wall(lambda: cls.statuses and cls.statuses[-1].state != 'active', 5.0)
        # A map and a plan per decision: one per action and the one that ended the goal.
        cls.decisions = cls.statuses[-1].actions + 1
        wait_wall(lambda: len(cls.maps) >= cls.decisions and len(cls.plans) >= cls.decisions, 5.0)
        cls.navigation = config('navigation.yaml')
        cls.map = config('obstacles.yaml')['layouts']['dead_end_line']['map']

    def test_1_the_map_has_the_configs_geometry_and_the_walls_it_saw(self):
        self.assertEqual(len(self.maps), self.decisions)
        mapping = self.navigation['mapping']
        grid = self.maps[-1]
        self.assertEqual(grid.header.frame_id, 'odom')
        self.assertGreater(grid.header.stamp.to_sec(), 0.0)
        self.assertAlmostEqual(grid.info.resolution, mapping['resolution'], places=6)
        self.assertEqual(grid.info.width, round(mapping['length'] / mapping['resolution']))
        self.assertEqual(grid.info.height, round(mapping['width'] / mapping['resolution']))
        self.assertAlmostEqual(grid.info.origin.position.x, mapping['origin_x'])
        self.assertAlmostEqual(grid.info.origin.position.y, mapping['origin_y'])
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertTrue(all(v == -1 or 0 <= v <= 100 for v in grid.data))
        self.assertIn(-1, grid.data)  # the far corners were never seen
        # Every occupied cell stands on a wall of the map or of the arena (within two cells), and the U's
        # walls show many of them.
        r = grid.info.resolution
        # The arena's walls stand just outside its 6 x 4 m edge: cells beyond 0.1 m inside it are theirs.
        inner = {'x': 0.0, 'y': 0.0, 'yaw': 0.0, 'length': 5.8, 'width': 3.8}
        on_walls = elsewhere = 0
        for i, value in enumerate(grid.data):
            if value < OCCUPIED:
                continue
            x = grid.info.origin.position.x + (i % grid.info.width + 0.5) * r
            y = grid.info.origin.position.y + (i // grid.info.width + 0.5) * r
            if any(near_box(x, y, box, 2 * r) for box in self.map['obstacles']):
                on_walls += 1
            elif near_box(x, y, inner, 0.0):
                elsewhere += 1
        print('snake/map after %d actions: %d occupied cells on the U, %d elsewhere inside the arena'
              % (self.statuses[-1].actions, on_walls, elsewhere))
        self.assertGreaterEqual(on_walls, 20)
        self.assertEqual(elsewhere, 0)

    def test_2_the_plan_runs_from_the_head_to_the_goal(self):
        self.assertEqual(len(self.plans), self.decisions)
        first = self.plans[0]
        self.assertEqual(first.header.frame_id, 'odom')
        self.assertGreater(len(first.poses), 2)
        # The first decision's plan starts at the head, where the episode placed it.
        start = self.placed.start.position
        head = first.poses[0].pose.position
        self.assertLess(math.hypot(head.x - start.x, head.y - start.y), 0.1)
        tolerance = self.navigation['planner']['goal_tolerance']
        end = first.poses[-1].pose.position
        goal = self.placed.goal
        self.assertLessEqual(math.hypot(end.x - goal.x, end.y - goal.y), tolerance + 1e-9)
        # Each map and plan is stamped with a decision's pose, the same for both.
        map_stamps = [m.header.stamp for m in self.maps]
        for plan in self.plans:
            self.assertIn(plan.header.stamp, map_stamps)
            self.assertTrue(all(p.header.frame_id == 'odom' and p.header.stamp == plan.header.stamp
                                for p in plan.poses))

    def test_3_the_episode_is_snake_evaluates_with_the_planner(self):
        final = self.statuses[-1]
        self.assertTrue(final.navigation)
        self.assertGreaterEqual(final.plans, 1)
        self.assertEqual((final.late_decisions, final.missed_decisions), (0, 0))
        decisions = {}
        for status in self.statuses:
            if status.state == 'active' and status.actions > 0:
                decisions[status.actions] = status.last_action
        actions = [decisions.get(k, -1) for k in range(1, final.actions + 1)]
        # The local goal was the plan's, not the goal, at some decision: the plan steered.
        self.assertTrue(any(abs(s.local_goal.x - s.goal.x) + abs(s.local_goal.y - s.goal.y) > 1e-6
                            for s in self.statuses if s.state == 'active' and s.actions > 0))
        args = argparse.Namespace(terrain='mud', policy='checkpoint', episodes=EPISODE + 1, seed=SEED,
                                  checkpoint=os.path.join(PACKAGE, 'models', 'obstacles.pt'), stem='mud',
                                  task='obstacles', map='dead_end_line',
                                  overrides=os.path.join(PACKAGE, 'config', 'planner.yaml'))
        with tempfile.TemporaryDirectory() as out:
            row, reference_actions, navigation = in_process(args, out)[EPISODE + 1]
        print('over ROS: %s in %d actions, %d plans, %d fallbacks, %d recoveries; in one process: %s in %s'
              % (final.state, final.actions, final.plans, final.fallback_actions, final.recoveries,
                 'reached' if row['reached_goal'] == '1' else 'not reached', row['steps']))
        self.assertEqual(actions, reference_actions)
        self.assertEqual(self.client.get_state() == GoalStatus.SUCCEEDED, row['reached_goal'] == '1')
        self.assertAlmostEqual(final.distance_to_goal, float(row['final_distance']), delta=5e-6)
        self.assertIsNotNone(navigation)
        self.assertEqual((final.plans, final.fallback_actions, final.recoveries, final.grid_path_actions),
                         (int(navigation['plans']), int(navigation['fallback_actions']),
                          int(navigation['recoveries']), int(navigation['grid_path_actions'])))


if __name__ == '__main__':
    rostest.rosrun('snake_ddqn', 'robot_nav', RobotNavTest)
