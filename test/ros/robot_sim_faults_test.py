#!/usr/bin/env python3
"""rostest checker of robot_sim_faults.test: the stand-in's pose latency as the controller receives it, and
the watchdog freezing the joint targets when the pose stream stops (the times are printed: docs/robot.md)."""
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory

from snake_ddqn.srv import ResetEpisode
from robot_sim_test import place_episode, wait_wall, WALL_TIMEOUT

POSE_LATENCY = 0.1   # [s], pose_stops.yaml
STOPS_AFTER = 4.0    # [s] of the episode, pose_stops.yaml
POSE_TIMEOUT = 0.5   # [s], the controller's default
COMMAND_PERIOD = 1.0 / 120.0  # [s], one physics step


class RobotSimFaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('robot_sim_faults_test')
        rospy.wait_for_service('/snake_robot_sim/reset_episode', timeout=60.0)
        cls.reset = rospy.ServiceProxy('/snake_robot_sim/reset_episode', ResetEpisode)
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert wait_wall(lambda: cls.client.wait_for_server(rospy.Duration(0.1)), 60.0), 'no move_base server'
        cls.poses, cls.joint_stamps, cls.commands = [], set(), []
        rospy.Subscriber('pose', PoseStamped, lambda m: cls.poses.append(m.header.stamp.to_sec()), queue_size=10000)
        rospy.Subscriber('joint_states', JointState, lambda m: cls.joint_stamps.add(round(m.header.stamp.to_sec(), 6)),
                         queue_size=10000)
        rospy.Subscriber('joint_trajectory', JointTrajectory,
                         lambda m: cls.commands.append((m.header.stamp.to_sec(), tuple(m.points[0].positions))),
                         queue_size=10000)

    def test_the_pose_arrives_late_and_its_end_freezes_the_joints(self):
        episode = place_episode(self.reset, 2021, 0)
        self.assertTrue(episode.success, episode.message)
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'odom'
        goal.target_pose.pose.position = episode.goal
        goal.target_pose.pose.orientation.w = 1.0
        self.client.send_goal(goal)
        self.assertTrue(wait_wall(lambda: self.client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                                  WALL_TIMEOUT), 'no result')
        # The shipped model needs 22 actions for this goal: the stream's stop at 4 s ends it first.
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED, self.client.get_goal_status_text())
        self.assertIn('no pose for', self.client.get_goal_status_text())
        rospy.sleep(0)  # the last messages in
        wait_wall(lambda: False, 0.5)
        poses = sorted(p for p in self.poses if p > 0.0)
        self.assertGreater(len(poses), 100)
        # Each pose arrives with the joint states of the step 100 ms after its capture (12 physics steps).
        arrivals = [round(p + POSE_LATENCY, 6) in self.joint_stamps for p in poses]
        self.assertTrue(all(arrivals), '%d of %d poses without joint states 100 ms after them'
                        % (arrivals.count(False), len(arrivals)))
        last_pose = poses[-1]
        changes = [stamp for (stamp, positions), (_, before) in zip(self.commands[1:], self.commands)
                   if positions != before]
        self.assertTrue(changes)
        frozen_after = changes[-1] - last_pose
        print('the last pose captured at %.4f s; the joint targets last changed %.4f s later (pose_timeout %.2f s)'
              % (last_pose, frozen_after, POSE_TIMEOUT))
        self.assertLessEqual(frozen_after, POSE_TIMEOUT + COMMAND_PERIOD + 1e-6)
        self.assertGreater(frozen_after, POSE_TIMEOUT - POSE_LATENCY - COMMAND_PERIOD)


if __name__ == '__main__':
    rostest.rosrun('snake_ddqn', 'robot_sim_faults', RobotSimFaultsTest)
