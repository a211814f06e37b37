#!/usr/bin/env python3
"""rostest checker of goal_detector_node beside the simulated camera (goal_detector.test): one detection per
image with the image's header, and its bearing and range against the ground truth: the goal of snake/state seen
from the head's full pose on TF (odom -> base_link), in the head frame as the detection's contract says."""
import bisect
import math
import os
import shutil
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image
from tf2_msgs.msg import TFMessage

from snake_ddqn.msg import EpisodeResult, GoalDetectionStamped, SnakeState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from node_runner import ChildProcess, Collector  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# Three episodes of the heuristic from seed 3's starts: 5 frames with the plant in view, 3 out of view (seed 0's:
# 3 in view, one of them with the head rolled 85 deg; seeds 1, 2 and 4: none or one).
EPISODES, SEED = 3, 3
MOUNT_X = 0.05  # [m] config/camera.yaml: the camera on the head's front face, no pitch
# The plant's silhouette's centroid above the ground [m]: config/camera.yaml's plant (radius 0.06, height 0.3) is a
# 0.24 m x 0.12 m stem (area 0.0288 m^2, centroid 0.12) under a half disc (0.00565 m^2, centroid 0.24 + 4 r / 3 pi).
PLANT_CENTROID_Z = (0.0288 * 0.12 + 0.00565 * (0.24 + 4 * 0.06 / (3 * math.pi))) / (0.0288 + 0.00565)
HALF_FOV_DEG = (50.0, 41.8)  # config/camera.yaml: 100 deg across 160 px, so 83.6 deg up 120 px
FAR = 4.0                    # [m] config/camera.yaml
# The plant must be seen when its centroid is inside the view by 10 deg (more than its half width, 1.7 deg at
# the nearest goal, 2 m, and its half height) and nearer than far by 0.5 m; it cannot be when outside by 10 deg
# or beyond far by 0.3 m (no pixel of it reaches that far).
IN_VIEW_MARGIN_DEG, SURE_NEAR, SURE_FAR = 10.0, FAR - 0.5, FAR + 0.3
# Tolerances (docs/vision.md): the detector's own error on rendered frames is <= 0.42 deg and +1.2 cm
# (test_goal_detector) and a pixel 0.85 deg; the head rolls in the gait (up to 85 deg on the default terrain),
# and then the plant lies across the image and its centroid's bearing in the head frame depends on which height
# it shows, which the ground truth takes as the silhouette's centroid: 0.05 m off at 2.4 m and a roll of 90 deg
# is 1.2 deg. The pose is the one the simulator published at the frame's physics step (not the next one: 8 ms
# later a rolling head had turned the plant's bearing by 2 deg).
BEARING_TOLERANCE_DEG = 2.0
RANGE_TOLERANCE = 0.05   # [m] + RANGE_TOLERANCE_FRACTION x range
RANGE_TOLERANCE_FRACTION = 0.03
STATE_MAX_GAP = 0.003    # [s wall] a frame's ground truth is the snake/state at most this long before it


def rotate_inverse(q, v):
    """v rotated by the inverse of the unit quaternion q = (x, y, z, w): a world vector in the body's frame."""
    x, y, z, w = -q[0], -q[1], -q[2], q[3]
    ux = (y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0])
    uux = (y * ux[2] - z * ux[1], z * ux[0] - x * ux[2], x * ux[1] - y * ux[0])
    return tuple(v[i] + 2 * w * ux[i] + 2 * uux[i] for i in range(3))


def ground_truth(goal, head):
    """The plant's centroid at `goal` seen from the camera on `head` (a TransformStamped odom -> base_link):
    (bearing [rad] and horizontal range [m] in the head frame's x-y plane, the centroid's angles off the optical
    axis across and up the image [deg])."""
    t, r = head.transform.translation, head.transform.rotation
    p = rotate_inverse((r.x, r.y, r.z, r.w), (goal.x - t.x, goal.y - t.y, PLANT_CENTROID_Z - t.z))
    forward, left, up = p[0] - MOUNT_X, p[1], p[2]
    return (math.atan2(left, forward), math.hypot(forward, left),
            math.degrees(math.atan2(left, forward)), math.degrees(math.atan2(up, forward)))


class FakeCamera(object):
    """A device's colour, camera info and 16UC1 depth topics under /<name>/, and the detections the node sends
    to /<name>/goal_detection."""

    def __init__(self, name):
        self.name = name
        self.colour = rospy.Publisher('/%s/color/image_raw' % name, Image, queue_size=10)
        self.info = rospy.Publisher('/%s/color/camera_info' % name, CameraInfo, queue_size=10)
        self.depth = rospy.Publisher('/%s/depth/image_raw' % name, Image, queue_size=10)
        self.detections = Collector('/%s/goal_detection' % name, GoalDetectionStamped)

    def launch_args(self):
        return ['image:=/%s/color/image_raw' % self.name, 'depth_image:=/%s/depth/image_raw' % self.name,
                'detections:=/%s/goal_detection' % self.name]

    def wait_for_the_node(self, timeout=30.0):
        deadline = time.time() + timeout
        while time.time() < deadline and min(p.get_num_connections() for p in (self.colour, self.info, self.depth)) == 0:
            time.sleep(0.1)
        time.sleep(0.5)  # the node's subscriptions to these publishers complete

    def publish(self, stamp, width, height, fx, cx, cy, box, depth_mm, encoding='bgr8'):
        """One frame: grey with no depth reading, the plant's green (b, g, r) over `box` (x, y, width, height)
        `depth_mm` away; the depth first (the pairing takes either order); then 0.2 s for it to be detected."""
        colour = bytearray(b'\x50\x50\x50' * width * height)
        depth = bytearray(2 * width * height)
        x0, y0, w, h = box
        for row in range(y0, y0 + h):
            for column in range(x0, x0 + w):
                colour[3 * (row * width + column):3 * (row * width + column) + 3] = b'\x28\xc8\x14'
                depth[2 * (row * width + column):2 * (row * width + column) + 2] = depth_mm.to_bytes(2, 'little')
        header = rospy.Header(stamp=stamp, frame_id='%s_color_optical_frame' % self.name)
        mono = encoding == 'mono8'
        image = Image(header=header, height=height, width=width, encoding=encoding, step=(1 if mono else 3) * width,
                      data=bytes(colour[:width * height] if mono else colour))
        info = CameraInfo(header=header, height=height, width=width, distortion_model='plumb_bob', D=[0.0] * 5,
                          K=[fx, 0, cx, 0, fx, cy, 0, 0, 1])
        self.depth.publish(Image(header=header, height=height, width=width, encoding='16UC1', step=2 * width,
                                 data=bytes(depth)))
        self.colour.publish(image)
        self.info.publish(info)
        time.sleep(0.2)

    def close(self):
        self.detections.close()
        for p in (self.colour, self.info, self.depth):
            p.unregister()


class GoalDetectorTest(unittest.TestCase):
    def test_a_detection_per_frame_with_the_true_bearing_and_range(self):
        tmp = tempfile.mkdtemp(prefix='snake_ddqn_goal_detector_test_')
        images = Collector('/snake/camera/image_raw', Image)
        detections = Collector('/snake/goal_detection', GoalDetectionStamped)
        states = Collector('/snake/state', SnakeState)
        tf = Collector('/tf', TFMessage)
        episodes = Collector('/evaluation/episode', EpisodeResult)  # the node waits for it (goal_detector.yaml)
        started = time.time()
        launch = ChildProcess(['roslaunch', 'snake_ddqn', 'evaluate.launch', 'goal_detector:=true',
                               'policy:=heuristic', 'episodes:=%d' % EPISODES, 'seed:=%d' % SEED,
                               'real_time_factor:=1.0', 'output_dir:=' + tmp, 'overrides:=' + os.path.join(HERE, 'goal_detector.yaml')])
        code = launch.wait(timeout=100)
        self.assertEqual(code, 0, launch.output)
        time.sleep(0.5)  # the last detection in flight
        rospy.loginfo('goal_detector_test: the launch took %.1f s', time.time() - started)
        self.assertIn('goal_detector_node', launch.output)

        got = detections.snapshot()
        frames = {m.header.stamp.to_nsec(): m for m in images.snapshot()}
        self.assertGreaterEqual(len(frames), 2 * EPISODES, launch.output)
        self.assertTrue(got, launch.output)
        by_stamp = {}
        for d in got:
            stamp = d.header.stamp.to_nsec()
            self.assertIn(stamp, frames, 'a detection stamped %d, no image' % stamp)
            self.assertNotIn(stamp, by_stamp, 'two detections of the image stamped %d' % stamp)
            self.assertEqual(d.header.frame_id, frames[stamp].header.frame_id)
            by_stamp[stamp] = d
        # A detection for every image since the detector's first (it may have missed the first while connecting).
        first = min(by_stamp)
        missing = [s for s in frames if s >= first and s not in by_stamp]
        self.assertEqual(missing, [], 'images without a detection')
        self.assertGreaterEqual(len(by_stamp), len(frames) - 3, 'the detector connected late')

        # The head's pose with each state: the simulator sends both with the same stamp at a physics step.
        heads = {t.header.stamp.to_nsec(): t for m in tf.snapshot() for t in m.transforms
                 if t.child_frame_id == 'base_link'}
        state_list = sorted(states.snapshot(), key=lambda m: m.header.stamp.to_nsec())
        state_stamps = [m.header.stamp.to_nsec() for m in state_list]
        in_view, out_of_view = [], []
        for stamp, d in sorted(by_stamp.items()):
            i = bisect.bisect_left(state_stamps, stamp)
            before = state_list[i - 1] if i > 0 else None
            after = state_list[i] if i < len(state_list) else None
            if before is None or after is None or (before.goal.x, before.goal.y) != (after.goal.x, after.goal.y):
                continue  # an episode's first or last frame: the reset lies between its states
            # The state of the frame's own physics step: published just before the frame (0.3-0.5 ms of wall time
            # here); a step later or earlier is 8 ms away, and a rolling head turns by degrees in it.
            state = before
            head = heads.get(state.header.stamp.to_nsec())
            if head is None or stamp - state.header.stamp.to_nsec() > STATE_MAX_GAP * 1e9:
                continue
            bearing, distance, across, up = ground_truth(state.goal, head)
            if (abs(across) < HALF_FOV_DEG[0] - IN_VIEW_MARGIN_DEG and abs(up) < HALF_FOV_DEG[1] - IN_VIEW_MARGIN_DEG
                    and distance < SURE_NEAR):
                in_view.append((d, bearing, distance))
            elif (abs(across) > HALF_FOV_DEG[0] + IN_VIEW_MARGIN_DEG or abs(up) > HALF_FOV_DEG[1] + IN_VIEW_MARGIN_DEG
                  or distance > SURE_FAR):
                out_of_view.append((d, bearing, distance))
        rospy.loginfo('goal_detector_test: %d frames, %d detections, %d with the plant in view, %d out of view; '
                      '(bearing error [deg], range error [m], true bearing [deg], true range [m]): %s',
                      len(frames), len(got), len(in_view), len(out_of_view),
                      ', '.join('(%+.2f, %+.3f, %+.1f, %.2f)' % (math.degrees(d.bearing - b), d.range - r,
                                                                 math.degrees(b), r) for d, b, r in in_view))
        for d, bearing, distance in in_view:
            self.assertTrue(d.visible, 'the plant %.2f m away at %.1f deg not seen' % (distance, math.degrees(bearing)))
            self.assertLess(abs(math.degrees(d.bearing - bearing)), BEARING_TOLERANCE_DEG, (d, bearing))
            self.assertLess(abs(d.range - distance), RANGE_TOLERANCE + RANGE_TOLERANCE_FRACTION * distance,
                            (d, distance))
            self.assertGreater(d.confidence, 0.0)
            self.assertGreater(d.box.width * d.box.height, 0)
        for d, bearing, distance in out_of_view:
            self.assertFalse(d.visible, (d, bearing, distance))
            self.assertTrue(math.isnan(d.bearing) and math.isnan(d.range), d)
        self.assertGreaterEqual(len(in_view), 3, 'too few frames with the plant in view to test')
        for c in (images, detections, states, tf, episodes):
            c.close()
        shutil.rmtree(tmp, ignore_errors=True)

    def test_a_real_cameras_messages_on_remapped_topics(self):
        """goal_detector.launch on a device's topics: bgr8, depth in 16UC1 millimetres, a principal point off the
        image's centre; a mono8 image is refused (no detection) with an error naming its encoding."""
        width, height, fx, cx, cy = 64, 48, 40.0, 30.0, 20.0  # the centre would be (31.5, 23.5)
        camera = FakeCamera('fake')
        launch = ChildProcess(['roslaunch', 'snake_ddqn', 'goal_detector.launch'] + camera.launch_args())
        try:
            camera.wait_for_the_node()
            # The plant's green on columns 40-43, rows 18-21, 2000 mm away; the rest grey at 0 (no reading).
            stamps = [rospy.Time(100 + i) for i in range(4)]
            for i, stamp in enumerate(stamps):
                camera.publish(stamp, width, height, fx, cx, cy, (40, 18, 4, 4), 2000,
                               encoding='mono8' if i == len(stamps) - 1 else 'bgr8')
            camera.detections.wait_for(len(stamps) - 1, 10.0)
            time.sleep(0.5)  # no detection of the mono8 image is on its way
        finally:
            launch.interrupt()
            launch.wait(timeout=30)
            camera.close()
        got = camera.detections.snapshot()
        self.assertEqual([d.header.stamp for d in got], stamps[:-1], launch.output)
        # Hand-computed: the centroid (41.5, 19.5) is 11.5 px right of cx: bearing -atan(11.5 / 40) (the
        # symmetric model's centre 31.5 would give -atan(10 / 40)); range: the median of 2 m x hypot(1, (u - cx)
        # / fx) over the 16 pixels (4 a column, columns 10..13 px right of cx) is the mean of columns 41 and 42's,
        # plus the plant's radius 0.06 m.
        expected_range = (math.hypot(1, 11 / fx) + math.hypot(1, 12 / fx)) + 0.06
        for d in got:
            self.assertEqual(d.header.frame_id, 'fake_color_optical_frame')
            self.assertTrue(d.visible)
            self.assertAlmostEqual(d.bearing, -math.atan(11.5 / fx), places=9)
            self.assertAlmostEqual(d.range, expected_range, places=5)
            self.assertEqual((d.box.x_offset, d.box.y_offset, d.box.width, d.box.height), (40, 18, 4, 4))
        self.assertIn("colour image: encoding 'mono8': expected rgb8 or bgr8", launch.output)

    def test_the_learned_detector_refuses_another_image_size_and_goes_on(self):
        """goal_detector.launch detector:=learned (the shipped weights, trained on 160 x 120 frames) on a camera
        of another size: each such frame is refused with an error naming both sizes, no detection and no crash;
        the frames of its own size that come after get one detection each."""
        camera = FakeCamera('fake_learned')
        launch = ChildProcess(['roslaunch', 'snake_ddqn', 'goal_detector.launch', 'detector:=learned']
                              + camera.launch_args())
        try:
            camera.wait_for_the_node()
            wrong = [rospy.Time(200 + i) for i in range(2)]
            right = [rospy.Time(300 + i) for i in range(2)]
            # A 320 x 240 camera (a common VGA half) and then one of the network's size, the plant 2 m away on both.
            for stamp in wrong:
                camera.publish(stamp, 320, 240, 134.2, 159.5, 119.5, (200, 90, 12, 30), 2000)
            for stamp in right:
                camera.publish(stamp, 160, 120, 67.1, 79.5, 59.5, (100, 45, 6, 15), 2000)
            camera.detections.wait_for(len(right), 20.0)
            time.sleep(0.5)  # nothing else on its way
            self.assertIsNone(launch.process.poll(), launch.output)  # still running
        finally:
            launch.interrupt()
            code = launch.wait(timeout=30)
            camera.close()
        got = camera.detections.snapshot()
        self.assertEqual([d.header.stamp for d in got], right, launch.output)
        for d in got:
            self.assertEqual(d.header.frame_id, 'fake_learned_color_optical_frame')
            # Either way a well-formed detection: seen with a bearing, or not seen with NaNs.
            self.assertTrue(d.visible or (math.isnan(d.bearing) and math.isnan(d.range)), d)
        self.assertIn('a frame of 320 x 240 px, expected the network\'s 160 x 120 px', launch.output)
        self.assertIn('frames unreadable', launch.output)
        self.assertEqual(code, 0, launch.output)

    def test_an_unknown_detector_is_refused_by_name(self):
        node = ChildProcess(['rosrun', 'snake_ddqn', 'goal_detector_node', '__name:=bad_goal_detector',
                             '_detector:=yolo'])
        code = node.wait(timeout=30)
        self.assertEqual(code, 2, node.output)  # kExitBadInput
        self.assertIn("rosparam /bad_goal_detector: key 'detector'", node.output)
        self.assertIn('yolo', node.output)
        self.assertIn('colour', node.output)
        self.assertIn('learned', node.output)
        # The learned detector without its weights: the key and the file named, the same exit status.
        node = ChildProcess(['rosrun', 'snake_ddqn', 'goal_detector_node', '__name:=bad_goal_detector',
                             '_detector:=learned', '_weights:=/no/such/detector.pt'])
        code = node.wait(timeout=30)
        self.assertEqual(code, 2, node.output)
        self.assertIn("key 'weights': value '/no/such/detector.pt'", node.output)


if __name__ == '__main__':
    rospy.init_node('goal_detector_test', anonymous=True)
    rostest.rosrun('snake_ddqn', 'goal_detector', GoalDetectorTest)
