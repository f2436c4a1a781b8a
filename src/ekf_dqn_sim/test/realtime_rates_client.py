#!/usr/bin/python3
"""rostest client: in realtime mode every topic arrives at its configured rate
(wall clock, real_time_factor 1)."""
import collections
import threading
import time
import unittest

import rospy
import rostest
from ekf_dqn_msgs.msg import MissionStatus
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, NavSatFix, PointCloud2

EXPECTED_HZ = {'/clock': (Clock, 10.0), 'gps/fix': (NavSatFix, 5.0), 'imu/data': (Imu, 10.0),
               'wheel_odom': (Odometry, 10.0), 'sonar': (PointCloud2, 10.0),
               'ground_truth/odom': (Odometry, 10.0), 'mission/status': (MissionStatus, 10.0),
               'camera/rgb/image_raw': (Image, 10.0), 'camera/depth/image_raw': (Image, 10.0),
               'camera/rgb/camera_info': (CameraInfo, 10.0)}
WINDOW = 4.0


class RatesTest(unittest.TestCase):
    def test_rates(self):
        rospy.init_node('realtime_rates_client')
        counts = collections.Counter()
        lock = threading.Lock()
        counting = [False]

        def cb(_, name):
            with lock:
                if counting[0]:
                    counts[name] += 1
        for name, (typ, _) in EXPECTED_HZ.items():
            rospy.Subscriber(name, typ, cb, callback_args=name)
        time.sleep(2.0)  # connect, and let the sim settle
        with lock:
            counting[0] = True
        time.sleep(WINDOW)
        with lock:
            counting[0] = False
        for name, (_, hz) in EXPECTED_HZ.items():
            rate = counts[name] / WINDOW
            self.assertAlmostEqual(rate, hz, delta=0.2 * hz,
                                   msg='%s at %.1f Hz, expected %.1f' % (name, rate, hz))


if __name__ == '__main__':
    rostest.rosrun('ekf_dqn_sim', 'realtime_rates', RatesTest)
