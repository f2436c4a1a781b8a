#!/usr/bin/env python3
"""Record, then replay: the simulator's sensors of a scripted lockstep drive go into a rosbag
(written by the client with the rosbag API, message time = stamp); with the simulator
stopped, `rosbag play --clock` feeds them to a fresh ekf_node in event mode, whose final
pose must match the recorded ground truth and which must accept (almost) every message."""
import math
import os
import shutil
import sys
import tempfile
import unittest

import rosbag
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bag_replay  # noqa: E402
from lockstep_driver import stamp_ns, wrap, yaw_of  # noqa: E402

PKG = 'ekf_dqn_system_tests'
SEED = 5
MAX_TICKS = 400
POSITION_TOLERANCE = 0.3   # m, final replayed EKF position vs ground truth
YAW_TOLERANCE = 0.15       # rad
MIN_ACCEPTED = 0.95        # share of each input the replayed EKF must accept


class EkfBag(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='ekf_bag_')
        config_dir = rospy.get_param('/system_tests/config_dir')
        world = rospy.get_param('/system_tests/world_file')
        try:
            cls.drive = bag_replay.record('simulator', config_dir, world, cls.tmp, SEED,
                                          MAX_TICKS)
            cls.replay = bag_replay.Replay('ekf_replay', config_dir, cls.tmp, cls.drive)
        except Exception:
            shutil.rmtree(cls.tmp, ignore_errors=True)
            raise
        cls.ticks, cls.truth, cls.counts = cls.drive.ticks, cls.drive.truth, cls.drive.counts
        cls.odoms, cls.diagnostics = cls.replay.odoms, cls.replay.diagnostics

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_0_bag_holds_the_drive(self):
        self.assertGreaterEqual(len(self.ticks), 300)
        with rosbag.Bag(self.drive.bag_path) as bag:
            info = bag.get_type_and_topic_info().topics
        for topic, count in self.counts.items():
            self.assertEqual(info[bag_replay.BAG_PREFIX + topic].message_count, count, topic)
        self.assertEqual(info['/tf_static'].message_count, 1)
        self.assertEqual(self.counts['mission/status'], len(self.ticks))
        self.assertEqual(self.counts['gps/fix'], (len(self.ticks) + 1) // 2)  # 5 Hz
        self.assertEqual(self.counts['initialpose'], 1)

    def test_1_final_pose_matches_ground_truth(self):
        self.assertTrue(self.odoms, 'the replayed ekf_node published nothing')
        final = max(self.odoms, key=lambda m: stamp_ns(m.header.stamp))
        stamp = stamp_ns(final.header.stamp)
        self.assertEqual(stamp, self.ticks[-1].stamp_ns, 'last output is not at the last tick')
        truth = self.truth[stamp].pose.pose
        est = final.pose.pose
        dxy = math.hypot(est.position.x - truth.position.x, est.position.y - truth.position.y)
        dyaw = abs(wrap(yaw_of(est.orientation) - yaw_of(truth.orientation)))
        s = bag_replay.score(bag_replay.pose_errors(self.odoms, self.truth))
        rospy.loginfo('ekf_bag: %d ticks replayed at x%.0f; final error %.4f m, yaw %.4f rad '
                      '(tolerance %.2f m, %.2f rad); %d outputs, RMSE %.4f m over the %d at '
                      'tick stamps', len(self.ticks), bag_replay.PLAY_RATE, dxy, dyaw,
                      POSITION_TOLERANCE, YAW_TOLERANCE, len(self.odoms), s['rmse'], s['ticks'])
        self.assertLess(dxy, POSITION_TOLERANCE)
        self.assertLess(dyaw, YAW_TOLERANCE)
        self.assertLess(s['rmse'], POSITION_TOLERANCE)

    def test_2_replayed_ekf_accepted_its_inputs(self):
        self.assertIsNotNone(self.diagnostics, 'no diagnostics from the replayed ekf_node')
        expected = {'initialpose': self.counts['initialpose'], 'gps': self.counts['gps/fix'],
                    'imu': self.counts['imu/data'], 'wheel_odom': self.counts['wheel_odom'],
                    'cmd_vel': self.counts['nav/cmd_vel']}
        counter = self.replay.counter
        report = {name: (counter(name, 'received'), counter(name, 'accepted'))
                  for name in expected}
        rejected = {name: {k: v for k, v in self.diagnostics['ekf_node: ' + name].items()
                           if k.startswith('rejected') and v}
                    for name in expected}
        rospy.loginfo('ekf_bag: (received, accepted) per input: %s; rejected: %s; in the bag: '
                      '%s', report, {k: v for k, v in rejected.items() if v}, expected)
        for name, count in expected.items():
            received, accepted = report[name]
            self.assertEqual(received, count, '%s: %s' % (name, self.diagnostics))
            self.assertGreaterEqual(accepted, MIN_ACCEPTED * count,
                                    '%s: %s' % (name, self.diagnostics))


if __name__ == '__main__':
    rospy.init_node('test_ekf_bag')
    rostest.rosrun(PKG, 'ekf_bag', EkfBag)
