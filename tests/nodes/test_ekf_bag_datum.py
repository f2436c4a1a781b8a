#!/usr/bin/env python3
"""Datum from the first fix: a scripted drive recorded with the simulator's datum elsewhere
on Earth (Sydney, -33.9, 151.2) is replayed into ekf_node in event mode with `datum: auto`,
no cmd_vel and no initialpose, as a robot's bag would be. The node must publish the first
fix as its datum (latched ekf/datum) and end within 0.3 m of the ground truth, which is
moved into the node's map (origin at that first fix) for the comparison."""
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
from ekf_dqn_learning.geodesy import EnuFrame  # noqa: E402

PKG = 'ekf_dqn_system_tests'
SEED = 7
MAX_TICKS = 400
DATUM = {'datum/latitude': -33.9, 'datum/longitude': 151.2, 'datum/altitude': 20.0}
FINAL_TOLERANCE = 0.3  # m


class EkfBagDatum(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        tmp = tempfile.mkdtemp(prefix='ekf_bag_datum_')
        config_dir = rospy.get_param('/system_tests/config_dir')
        world = rospy.get_param('/system_tests/world_file')
        try:
            cls.drive = bag_replay.record('sim_sydney', config_dir, world, tmp, SEED, MAX_TICKS,
                                          sim_extra=DATUM)
            cls.replay = bag_replay.Replay('ekf_auto_datum', config_dir, tmp, cls.drive,
                                           with_commands=False,
                                           inputs=('gps/fix', 'imu/data', 'wheel_odom'),
                                           extra={'datum': 'auto'})
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        cls.first_fix = next(t.messages['gps/fix'] for t in cls.drive.ticks
                             if 'gps/fix' in t.messages)
        enu = EnuFrame(DATUM['datum/latitude'], DATUM['datum/longitude'],
                       DATUM['datum/altitude'])
        cls.offset = enu.from_geodetic(cls.first_fix.latitude, cls.first_fix.longitude,
                                       cls.first_fix.altitude)[:2]
        cls.score = bag_replay.score(bag_replay.pose_errors(cls.replay.odoms, cls.drive.truth,
                                                            cls.offset))
        rospy.loginfo('ekf_bag_datum: datum %s; map origin %.3f, %.3f m from the simulator\'s; '
                      'RMSE %.4f m, final error %.4f m over %d ticks', cls.replay.datum and
                      (cls.replay.datum.latitude, cls.replay.datum.longitude), cls.offset[0],
                      cls.offset[1], cls.score['rmse'], cls.score['final'], cls.score['ticks'])

    def test_0_datum_is_the_first_fix(self):
        datum = self.replay.datum
        self.assertIsNotNone(datum, 'no ekf/datum published')
        self.assertEqual((datum.latitude, datum.longitude, datum.altitude),
                         (self.first_fix.latitude, self.first_fix.longitude,
                          self.first_fix.altitude))
        self.assertEqual(datum.header.frame_id, 'map')

    def test_1_final_error_against_ground_truth(self):
        self.assertGreater(self.score['ticks'], 300)
        self.assertLess(self.score['final'], FINAL_TOLERANCE)
        self.assertLess(math.hypot(*self.offset), 1.5)  # the first fix is where the robot starts

    def test_2_fixes_accepted(self):
        received = self.replay.counter('gps', 'received')
        self.assertEqual(received, self.drive.counts['gps/fix'])
        self.assertGreaterEqual(self.replay.counter('gps', 'accepted'), 0.95 * received)


if __name__ == '__main__':
    rospy.init_node('test_ekf_bag_datum')
    rostest.rosrun(PKG, 'ekf_bag_datum', EkfBagDatum)
