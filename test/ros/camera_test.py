#!/usr/bin/env python3
"""rostest checker of the head camera's topics (camera.test): encodings, sizes, intrinsics, frames, the optical
frame on TF (REP 103: z forward, x right, y down) and a rosbag recording of the images."""
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rosgraph
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image
from tf2_msgs.msg import TFMessage

from snake_ddqn.msg import EpisodeResult

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import ChildProcess, Collector  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH, HEIGHT, FOV_DEG, PITCH_DEG = 160, 120, 100.0, 10.0  # config/camera.yaml and camera_on.yaml
OPTICAL = 'camera_optical_frame'


def rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    # v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(v[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3))


class CameraTest(unittest.TestCase):
    def test_images_camera_info_depth_and_the_optical_frame(self):
        tmp = tempfile.mkdtemp(prefix='snake_ddqn_camera_test_')
        images = Collector('/snake/camera/image_raw', Image)
        infos = Collector('/snake/camera/camera_info', CameraInfo)
        depths = Collector('/snake/camera/depth/image_raw', Image)
        static = Collector('/tf_static', TFMessage)
        episodes = Collector('/evaluation/episode', EpisodeResult)  # the node waits for it (camera_on.yaml)
        bag_path = os.path.join(tmp, 'camera.bag')
        # The recorder itself, not the rosbag wrapper: the wrapper exits on SIGINT before its child has closed
        # the bag (renamed camera.bag.active to camera.bag), so waiting for the wrapper does not wait for the bag.
        bag = subprocess.Popen(['rosrun', 'rosbag', 'record', '-O', bag_path, '/snake/camera/image_raw',
                                '/snake/camera/camera_info', '/snake/camera/depth/image_raw'],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            # The recorder subscribed before the node starts (it starts slowly on a loaded machine).
            master = rosgraph.Master('/camera_test')
            deadline = time.time() + 60.0
            while time.time() < deadline:
                subscribers = dict(master.getSystemState()[1]).get('/snake/camera/depth/image_raw', [])
                if any(n.startswith('/record') for n in subscribers):
                    break
                time.sleep(0.2)
            launch = ChildProcess(['roslaunch', 'snake_ddqn', 'evaluate.launch', 'policy:=heuristic', 'episodes:=4',
                                   'publish_rate:=50.0', 'real_time_factor:=1.0', 'output_dir:=' + tmp,
                                   'overrides:=' + os.path.join(HERE, 'camera_on.yaml')])
            code = launch.wait(timeout=200)
            self.assertEqual(code, 0, launch.output)
            time.sleep(1.0)  # the last messages in flight
        finally:
            bag.send_signal(subprocess.signal.SIGINT)
            bag.wait(timeout=30)

        # One frame after each reset and each action: 4 episodes x (1 + 4). The node waits for the episode topic's
        # subscriber only; on a loaded machine the camera topics' connections may come some frames later.
        got = images.snapshot()
        self.assertGreaterEqual(len(got), 8, launch.output)
        for m in got:
            self.assertEqual(m.encoding, 'rgb8')
            self.assertEqual((m.width, m.height, m.step), (WIDTH, HEIGHT, 3 * WIDTH))
            self.assertEqual(len(m.data), 3 * WIDTH * HEIGHT)
            self.assertEqual(m.header.frame_id, OPTICAL)
        fx = WIDTH / 2.0 / math.tan(math.radians(FOV_DEG) / 2.0)
        info_stamps = set()
        for m in infos.snapshot():
            self.assertEqual((m.width, m.height), (WIDTH, HEIGHT))
            self.assertEqual(m.header.frame_id, OPTICAL)
            self.assertAlmostEqual(m.K[0], fx, places=6)
            self.assertAlmostEqual(m.K[4], fx, places=6)
            self.assertEqual((m.K[2], m.K[5]), (WIDTH / 2.0 - 0.5, HEIGHT / 2.0 - 0.5))
            self.assertEqual(m.distortion_model, 'plumb_bob')
            info_stamps.add(m.header.stamp.to_nsec())
        # CameraPublisher sends an image and its info with the same stamp. Either subscription may connect some
        # frames after the other; from the later one's first message on, the two streams pair one to one.
        image_stamps = set(m.header.stamp.to_nsec() for m in got)
        both_from = max(min(image_stamps), min(info_stamps))
        self.assertEqual(sorted(s for s in image_stamps if s >= both_from),
                         sorted(s for s in info_stamps if s >= both_from))
        self.assertGreaterEqual(len([s for s in image_stamps if s >= both_from]), 6, (image_stamps, info_stamps))
        depth = depths.snapshot()
        self.assertGreaterEqual(len(depth), 8)
        for m in depth:
            self.assertEqual(m.encoding, '32FC1')
            self.assertEqual((m.width, m.height, m.step), (WIDTH, HEIGHT, 4 * WIDTH))
            self.assertEqual(m.header.frame_id, OPTICAL)
            values = struct.unpack('<%df' % (WIDTH * HEIGHT), bytes(m.data))
            seen = [d for d in values if math.isfinite(d)]
            # The lower half sees the ground within 4 m; nothing is NaN; +-Inf only beyond far or nearer than near.
            self.assertGreater(len(seen), WIDTH * HEIGHT // 4)
            self.assertTrue(all(0.02 <= d <= 4.0 for d in seen))
            self.assertFalse(any(math.isnan(d) for d in values))

        # robot_state_publisher's static transform of the URDF's fixed joint: at the head's front face, the
        # optical z pitched 10 deg down from the head's x, x to the head's right, y down.
        # A latched message comes once per connection, and on CI's loaded machine this subscriber once got it twice
        # from the one robot_state_publisher: the frame must have one definition, however often it arrives.
        joints = [t for m in static.snapshot() for t in m.transforms if t.child_frame_id == OPTICAL]
        definitions = set((t.header.frame_id, t.transform.translation.x, t.transform.translation.y,
                           t.transform.translation.z, t.transform.rotation.x, t.transform.rotation.y,
                           t.transform.rotation.z, t.transform.rotation.w) for t in joints)
        self.assertEqual(len(definitions), 1, static.snapshot())
        t = joints[0]
        self.assertEqual(t.header.frame_id, 'base_link')
        self.assertAlmostEqual(t.transform.translation.x, 0.05, places=9)
        self.assertAlmostEqual(t.transform.translation.y, 0.0, places=9)
        self.assertAlmostEqual(t.transform.translation.z, 0.0, places=9)
        r = t.transform.rotation
        q = (r.x, r.y, r.z, r.w)
        c, s = math.cos(math.radians(PITCH_DEG)), math.sin(math.radians(PITCH_DEG))
        for axis, expected in (((0, 0, 1), (c, 0, -s)), ((1, 0, 0), (0, -1, 0)), ((0, 1, 0), (-s, 0, -c))):
            for a, b in zip(rotate(q, axis), expected):
                self.assertAlmostEqual(a, b, places=6)

        self.assertTrue(os.path.exists(bag_path), os.listdir(tmp))
        with rosbag.Bag(bag_path) as recorded:
            counts = recorded.get_type_and_topic_info().topics
        self.assertGreaterEqual(counts['/snake/camera/image_raw'].message_count, 4)
        self.assertGreaterEqual(counts['/snake/camera/depth/image_raw'].message_count, 4)
        for c in (images, infos, depths, static, episodes):
            c.close()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    rospy.init_node('camera_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'camera', CameraTest)
