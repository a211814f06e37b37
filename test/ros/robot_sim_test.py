#!/usr/bin/env python3
"""rostest checker of snake_controller driving snake_robot_sim (robot_sim.test): actionlib's
SimpleActionClient on move_base, the stand-in's ~reset_episode, ~stop, the emergency stop and the latched
controller/status. Under /use_sim_time the stand-in's clock moves only while commanded (lockstep), so every
wait here is in wall time."""
import csv
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, TransformStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from std_msgs.msg import Bool
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage
from trajectory_msgs.msg import JointTrajectory

from snake_ddqn.msg import RobotControllerStatus
from snake_ddqn.srv import ResetEpisode

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', 'scripts'))
from robot_eval import place_episode, wait_wall  # noqa: E402  (the evaluation script's, one place)

WALL_TIMEOUT = 90.0  # [s wall] for an episode of at most 100 actions in lockstep


class RobotSimTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('robot_sim_test')
        rospy.wait_for_service('/snake_robot_sim/reset_episode', timeout=60.0)
        cls.reset = rospy.ServiceProxy('/snake_robot_sim/reset_episode', ResetEpisode)
        cls.stop = rospy.ServiceProxy('/snake_controller/stop', Trigger)
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(0)) or wait_wall(
            lambda: cls.client.wait_for_server(rospy.Duration(0.1)), 60.0), 'no move_base action server'
        cls.statuses = []
        cls.status_sub = rospy.Subscriber('controller/status', RobotControllerStatus, cls.statuses.append)
        cls.estop_pub = rospy.Publisher('emergency_stop', Bool, queue_size=1, latch=True)
        cls.commands = []  # (stamp [s], positions) of every joint command
        cls.command_sub = rospy.Subscriber(
            'joint_trajectory', JointTrajectory,
            lambda m: cls.commands.append((m.header.stamp.to_sec(), tuple(m.points[0].positions))), queue_size=10000)

    def goal(self, index):
        episode = place_episode(self.reset, 2021, index)  # Table II's evaluation seed
        self.assertTrue(episode.success, episode.message)
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.pose.position = episode.goal
        goal.target_pose.pose.orientation.w = 1.0
        return episode, goal

    def last_status(self):
        return self.statuses[-1] if self.statuses else None

    def test_1_the_shipped_model_reaches_an_evaluation_episodes_goal(self):
        episode, goal = self.goal(0)
        start_distance = math.hypot(episode.goal.x - episode.start.position.x, episode.goal.y - episode.start.position.y)
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                                  WALL_TIMEOUT), 'no result')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertIn('reached', self.client.get_goal_status_text())
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().state == 'succeeded', 5.0))
        status = self.last_status()
        self.assertTrue(status.holding)
        self.assertLessEqual(status.distance_to_goal, status.goal_tolerance)
        self.assertEqual(status.goal_tolerance, 1.0)  # the trained goal radius
        self.assertGreater(start_distance, 1.0)
        self.assertGreaterEqual(status.actions, 1)
        # Lockstep: every decision on its pose's gait phase, no command cut by a limit.
        self.assertEqual((status.late_decisions, status.missed_decisions, status.limited_commands), (0, 0, 0))
        # Over ROS in lockstep the episode is the one snake_evaluate runs in one process from the same seed: the
        # same number of actions and the same end (its CSV has 6 significant digits).
        with tempfile.TemporaryDirectory() as out:
            subprocess.run(['rosrun', 'snake_ddqn', 'snake_evaluate', '--out', out, '--policy', 'checkpoint',
                            '--episodes', '1'], check=True, stdout=subprocess.DEVNULL)
            with open(out + '/checkpoint/mud_episodes.csv') as f:
                in_process = next(csv.DictReader(f))
        self.assertEqual(in_process['reached_goal'], '1')
        self.assertEqual(status.actions, int(in_process['steps']))
        self.assertAlmostEqual(status.distance_to_goal, float(in_process['final_distance']), delta=5e-6)
        # Feedback during the run: a status per decision, each with its beta and gait.
        active = [s for s in self.statuses if s.state == 'active' and s.actions > 0]
        self.assertGreaterEqual(len(active), status.actions - 1)
        self.assertTrue(all(s.gait in ('rectilinear', 'left_serpentine', 'right_serpentine') for s in active))

    def test_2_stop_freezes_the_joints_and_ends_the_goal(self):
        _, goal = self.goal(1)
        del self.statuses[:]
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().actions >= 2, WALL_TIMEOUT))
        answer = self.stop()
        self.assertTrue(answer.success, answer.message)
        self.assertTrue(wait_wall(lambda: self.client.get_state() == GoalStatus.ABORTED, 10.0),
                        self.client.get_goal_status_text())
        self.assertEqual(self.client.get_goal_status_text(), '~stop')
        self.assertTrue(wait_wall(lambda: self.last_status().state == 'stopped', 5.0))
        self.assertTrue(self.last_status().holding)
        # Frozen within one command period: no command after the stop moves a joint.
        stopped_at = self.last_status().header.stamp.to_sec()
        last_change, frozen = self.frozen_after(stopped_at)
        print('~stop at %.4f s; the joint targets last changed at %.4f s' % (stopped_at, last_change))
        self.assertTrue(frozen)

    def test_3_a_cancelled_goal_is_preempted_and_held(self):
        _, goal = self.goal(2)
        del self.statuses[:]
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().actions >= 1, WALL_TIMEOUT))
        self.client.cancel_goal()
        self.assertTrue(wait_wall(lambda: self.client.get_state() == GoalStatus.PREEMPTED, 10.0),
                        self.client.get_goal_status_text())
        self.assertTrue(wait_wall(lambda: self.last_status().state == 'stopped', 5.0))
        self.assertIn('cancelled', self.last_status().reason)

    def frozen_after(self, stamp):
        """The stamp [s] of the last command that moved a joint, and whether none after `stamp` did."""
        time.sleep(0.5)
        changes = [t for (t, positions), (_, before) in zip(self.commands[1:], self.commands) if positions != before]
        return (changes[-1] if changes else None), bool(changes) and changes[-1] <= stamp + 1e-9

    def test_4_the_emergency_stop_holds_until_released(self):
        # During a goal: frozen within the command period the message arrives in, the goal aborted.
        _, goal = self.goal(3)
        del self.statuses[:]
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().actions >= 2, WALL_TIMEOUT))
        self.estop_pub.publish(Bool(data=True))
        self.assertTrue(wait_wall(lambda: self.client.get_state() == GoalStatus.ABORTED, 10.0))
        self.assertTrue(wait_wall(lambda: self.last_status().state == 'stopped', 5.0))
        stopped_at = self.last_status().header.stamp.to_sec()
        last_change, frozen = self.frozen_after(stopped_at)
        print('emergency stop at %.4f s; the joint targets last changed at %.4f s' % (stopped_at, last_change))
        self.assertTrue(frozen)
        # While held, a new goal is refused.
        _, goal = self.goal(3)
        time.sleep(0.5)
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.client.get_state() == GoalStatus.ABORTED, 10.0))
        self.assertIn('emergency stop', self.client.get_goal_status_text())
        self.estop_pub.publish(Bool(data=False))
        time.sleep(0.5)
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                                  WALL_TIMEOUT))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())

    def wait_done(self, client):
        return wait_wall(lambda: client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE), WALL_TIMEOUT)

    def test_5_a_second_goal_preempts_the_first(self):
        _, first = self.goal(4)
        del self.statuses[:]
        self.client.send_goal(first)
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().actions >= 1, WALL_TIMEOUT))
        other = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(wait_wall(lambda: other.wait_for_server(rospy.Duration(0.1)), 30.0))
        second = MoveBaseGoal()
        second.target_pose = first.target_pose
        other.send_goal(second)
        self.assertTrue(wait_wall(lambda: self.client.get_state() == GoalStatus.PREEMPTED, 10.0),
                        self.client.get_goal_status_text())
        self.assertTrue(self.wait_done(other))
        self.assertEqual(other.get_state(), GoalStatus.SUCCEEDED, other.get_goal_status_text())

    def test_6_a_goal_on_move_base_simple_goal_is_reached(self):
        episode, _ = self.goal(5)
        del self.statuses[:]
        publisher = rospy.Publisher('move_base_simple/goal', PoseStamped, queue_size=1, latch=True)
        goal = PoseStamped()
        goal.header.frame_id = 'odom'
        goal.pose.position = episode.goal
        goal.pose.orientation.w = 1.0
        publisher.publish(goal)
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().state == 'succeeded',
                                  WALL_TIMEOUT), self.last_status())
        self.assertAlmostEqual(self.last_status().goal.x, episode.goal.x, places=9)
        publisher.unregister()

    def test_7_a_goal_in_another_frame_goes_through_tf(self):
        # A lab frame 1 m along x and 2 m along y from odom, turned by 90 deg: the lab point (a, b) is the odom
        # point (1 - b, 2 + a).
        episode, _ = self.goal(6)
        tf_static = rospy.Publisher('/tf_static', TFMessage, queue_size=1, latch=True)
        lab = TransformStamped()
        lab.header.frame_id = 'odom'
        lab.child_frame_id = 'lab'
        lab.transform.translation.x, lab.transform.translation.y = 1.0, 2.0
        lab.transform.rotation.z, lab.transform.rotation.w = math.sin(math.pi / 4), math.cos(math.pi / 4)
        tf_static.publish(TFMessage(transforms=[lab]))
        time.sleep(1.0)
        del self.statuses[:]
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'lab'
        goal.target_pose.pose.position.x = episode.goal.y - 2.0
        goal.target_pose.pose.position.y = 1.0 - episode.goal.x
        goal.target_pose.pose.orientation.w = 1.0
        self.client.send_goal(goal)
        self.assertTrue(self.wait_done(self.client))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertAlmostEqual(self.last_status().goal.x, episode.goal.x, places=9)
        self.assertAlmostEqual(self.last_status().goal.y, episode.goal.y, places=9)

    def test_8_robot_eval_writes_the_usual_csvs_and_resumes(self):
        # scripts/robot_eval.py on these nodes: two evaluation episodes over ROS, compared with snake_evaluate's.
        script = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', 'scripts', 'robot_eval.py')
        with tempfile.TemporaryDirectory() as out:
            command = [script, '--attach', '--out', out, '--episodes', '2', '--compare']
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
            self.assertEqual(done.returncode, 0, done.stdout)
            with open(out + '/checkpoint/mud_episodes.csv') as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r['episode'] for r in rows], ['1', '2'])
            self.assertEqual([r['steps'] for r in rows], ['22', '15'])  # snake_evaluate's first two episodes
            self.assertEqual([r['reached_goal'] for r in rows], ['1', '1'])
            with open(out + '/checkpoint/mud_comparison.csv') as f:
                self.assertEqual([r['same_actions'] for r in csv.DictReader(f)], ['1', '1'])
            with open(out + '/checkpoint/mud_summary.csv') as f:
                summary = next(csv.DictReader(f))
            self.assertEqual((summary['episodes'], summary['successes'], summary['mean_steps']), ('2', '2', '18.5'))
            # The same arguments again: nothing left to run, the files unchanged; other arguments: refused.
            with open(out + '/checkpoint/mud_episodes.csv') as f:
                before = f.read()
            again = subprocess.run(command[:-1], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   timeout=60)
            self.assertEqual(again.returncode, 0, again.stdout)
            with open(out + '/checkpoint/mud_episodes.csv') as f:
                self.assertEqual(f.read(), before)
            other = subprocess.run([script, '--attach', '--out', out, '--episodes', '2', '--seed', '7'],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
            self.assertEqual(other.returncode, 2, other.stdout)
            self.assertIn('seed: 2021, not 7', other.stdout)

    def test_9_a_goal_reached_at_its_start_succeeds_after_one_that_succeeded(self):
        # A goal already within the tolerance ends at its first decision, in the state the goal before it ended
        # in (succeeded): the result must still come (under pose noise the stand-in's episodes do this).
        episode, goal = self.goal(7)
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                                  WALL_TIMEOUT))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().state == 'succeeded', 5.0))
        near = MoveBaseGoal()
        near.target_pose.header.frame_id = 'odom'
        near.target_pose.pose.position.x = self.last_status().goal.x
        near.target_pose.pose.position.y = self.last_status().goal.y
        near.target_pose.pose.orientation.w = 1.0
        del self.statuses[:]
        self.client.send_goal(near)  # the head is within 1 m of it: reached at once
        self.assertTrue(wait_wall(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                                  10.0), 'no result for a goal reached at its start')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertTrue(wait_wall(lambda: self.last_status() and self.last_status().state == 'succeeded', 5.0))
        self.assertEqual(self.last_status().actions, 0)


if __name__ == '__main__':
    rostest.rosrun('snake_ddqn', 'robot_sim', RobotSimTest)
