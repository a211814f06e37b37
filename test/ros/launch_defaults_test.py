#!/usr/bin/env python3
"""rostest checker: every launch file of the package keeps its nodes on the local machine by default (no
<machine> tags; ROS_HOSTNAME=localhost when neither ROS_HOSTNAME nor ROS_IP is set) and respects an address the
user chose for a trusted network."""
import glob
import os
import unittest

import roslaunch.config
import roslib.packages
import rostest

LAUNCH_DIR = os.path.join(roslib.packages.get_pkg_dir('snake_ddqn'), 'launch')


def load(path, environment):
    """The launch configuration of `path` as roslaunch would build it with `environment` in effect."""
    saved = {k: os.environ.get(k) for k in ('ROS_HOSTNAME', 'ROS_IP')}
    try:
        for key in saved:
            os.environ.pop(key, None)
        os.environ.update(environment)
        return roslaunch.config.load_config_default([path], None, verbose=False)
    finally:
        for key, value in saved.items():
            os.environ.pop(key, None)
            if value is not None:
                os.environ[key] = value


class LaunchDefaultsTest(unittest.TestCase):
    def launch_files(self):
        files = sorted(glob.glob(os.path.join(LAUNCH_DIR, '*.launch')))
        self.assertGreaterEqual(len(files), 4)
        return files

    def test_nodes_stay_on_this_machine_by_default(self):
        for path in self.launch_files():
            config = load(path, {})
            self.assertTrue(config.nodes, path)
            for node in config.nodes:
                self.assertIn(node.machine_name, (None, ''), '%s: %s runs on a <machine>' % (path, node.name))
                self.assertIn(('ROS_HOSTNAME', 'localhost'), node.env_args, '%s: %s' % (path, node.name))
            self.assertEqual(set(config.machines) - {''}, set(), '%s declares machines' % path)

    def test_an_address_set_by_the_user_is_kept(self):
        for path in self.launch_files():
            for environment, expected in (({'ROS_IP': '10.1.2.3'}, '10.1.2.3'),
                                          ({'ROS_HOSTNAME': 'robot.lab'}, 'robot.lab')):
                for node in load(path, environment).nodes:
                    self.assertIn(('ROS_HOSTNAME', expected), node.env_args, '%s: %s' % (path, node.name))


if __name__ == '__main__':
    rostest.rosrun('snake_ddqn', 'launch_defaults', LaunchDefaultsTest)
