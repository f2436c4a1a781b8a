#!/usr/bin/env python3
"""Sensor frames from tf, no commands: the same scripted drive is recorded twice, with the
default sensor mounting and with the IMU mounted sideways (roll pi/2, yaw pi/2) plus a GPS
antenna offset; both bags are replayed into ekf_node in event mode *without* cmd_vel
(constant-velocity motion model). The rotated mounting must reach the default's accuracy:
position RMSE within 0.05 m of it, pose NEES inside the chi-square band."""
import math
import os
import shutil
import sys
import tempfile
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import bag_replay  # noqa: E402

PKG = 'ekf_dqn_system_tests'
SEED = 5
MAX_TICKS = 400
ROTATED = {'imu/mount_roll': math.pi / 2, 'imu/mount_yaw': math.pi / 2, 'imu/mount_x': 0.1,
           'gps/antenna_x': -0.15, 'gps/antenna_y': 0.1}
RMSE_MARGIN = 0.05         # m, rotated vs default mounting
FINAL_TOLERANCE = 0.3      # m
MIN_INSIDE = 0.90          # share of ticks whose pose NEES is inside the 95 % chi2(3) band


class EkfBagMounting(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='ekf_bag_mounting_')
        config_dir = rospy.get_param('/system_tests/config_dir')
        world = rospy.get_param('/system_tests/world_file')
        cls.scores = {}
        try:
            for name, extra in (('default', None), ('rotated', ROTATED)):
                drive = bag_replay.record('sim_' + name, config_dir, world, cls.tmp, SEED,
                                          MAX_TICKS, sim_extra=extra)
                replay = bag_replay.Replay('ekf_' + name, config_dir, cls.tmp, drive,
                                           with_commands=False)
                cls.scores[name] = bag_replay.score(bag_replay.pose_errors(replay.odoms,
                                                                           drive.truth))
                cls.scores[name]['replay'] = replay
        finally:
            shutil.rmtree(cls.tmp, ignore_errors=True)
        for name, s in cls.scores.items():
            rospy.loginfo('ekf_bag_mounting %s, no cmd_vel: RMSE %.4f m, final %.4f m, NEES '
                          'mean %.2f (band %.2f-%.2f), %.1f %% of %d ticks inside the 95 %% band',
                          name, s['rmse'], s['final'], s['nees'], s['band'][0], s['band'][1],
                          100 * s['inside'], s['ticks'])

    def test_0_rotated_mounting_as_accurate_as_default(self):
        default, rotated = self.scores['default'], self.scores['rotated']
        self.assertLessEqual(rotated['rmse'], default['rmse'] + RMSE_MARGIN)
        for s in (default, rotated):
            self.assertLess(s['final'], FINAL_TOLERANCE)

    def test_1_nees_inside_the_band(self):
        for name, s in self.scores.items():
            self.assertGreaterEqual(s['inside'], MIN_INSIDE, name)
            self.assertLess(s['nees'], s['band'][1], name)

    def test_2_every_message_used(self):
        for name, s in self.scores.items():
            replay = s['replay']
            for sensor in ('gps', 'imu', 'wheel_odom'):
                received = replay.counter(sensor, 'received')
                self.assertGreater(received, 0, (name, sensor))
                # The first messages may come before /tf_static (dropped, counted).
                self.assertGreaterEqual(replay.counter(sensor, 'accepted'), 0.95 * received,
                                        (name, sensor, replay.diagnostics))
            self.assertEqual(replay.counter('cmd_vel', 'received'), 0)


if __name__ == '__main__':
    rospy.init_node('test_ekf_bag_mounting')
    rostest.rosrun(PKG, 'ekf_bag_mounting', EkfBagMounting)
