#!/usr/bin/env python3
"""ekf_node on the real simulator in lockstep, along the scripted three-action route:
accuracy against ground truth, exactly one estimate per tick, and 1-step predictions
consistent with the next tick's estimate."""
import math
import os
import sys
import time
import unittest

import numpy
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from lockstep_driver import LockstepDriver, load_targets, scripted_route, stamp_ns  # noqa: E402

PKG = 'ekf_dqn_system_tests'
SEED = 11
MAX_TICKS = 400
CHI2_2DOF_99 = 9.21


def xy(pose):
    return numpy.array([pose.position.x, pose.position.y])


def xy_cov(covariance):
    c = covariance
    return numpy.array([[c[0], c[1]], [c[6], c[7]]])


class EkfWithSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.gps_sigma = rospy.get_param('/simulator/gps/sigma_horizontal')
        cls.horizon = rospy.get_param('/ekf/prediction/horizon')
        # The stack gives the EKF the simulator's tick by name: one value for both.
        assert rospy.get_param('/ekf/prediction/period') == 'simulator/control_period'
        cls.period = rospy.get_param('/simulator/control_period')
        targets = load_targets(rospy.get_param('/simulator/world_file'))
        cls.driver = LockstepDriver(with_ekf=True)
        cls.driver.connect()
        cls.ticks = cls.driver.drive(SEED, scripted_route(targets), MAX_TICKS)
        time.sleep(1.0)  # a duplicate ekf/odom of the last tick would arrive by now
        cls.stamps = [t.stamp_ns for t in cls.ticks]
        cls.truth = numpy.array([xy(t.messages['ground_truth/odom'].pose.pose)
                                 for t in cls.ticks])
        cls.est = numpy.array([xy(t.messages['ekf/odom'].pose.pose) for t in cls.ticks])
        last = cls.ticks[-1].status
        rospy.loginfo('ekf_with_sim: %d ticks, targets reached %d, termination %d (%s)',
                      len(cls.ticks), last.targets_reached, last.termination,
                      last.termination_reason)

    @classmethod
    def tearDownClass(cls):
        cls.driver.close()

    def test_0_route_drives_long_enough_without_collision(self):
        self.assertGreaterEqual(len(self.ticks), 300)
        self.assertFalse(any(t.status.collided or t.status.hit_person for t in self.ticks))
        self.assertGreaterEqual(self.ticks[-1].status.targets_reached, 2)

    def test_1_exactly_one_ekf_odom_per_tick(self):
        t0 = self.stamps[0]
        seen = {s: n for s, n in self.driver.ekf_odom_stamps.items() if s >= t0}
        self.assertEqual(sorted(seen), self.stamps, 'ekf/odom stamps are not the tick stamps')
        self.assertEqual({n for n in seen.values()}, {1},
                         {s: n for s, n in seen.items() if n != 1})
        for tick in self.ticks:
            self.assertEqual(stamp_ns(tick.messages['ekf/odom'].header.stamp), tick.stamp_ns)

    def test_2_position_rmse_below_half_gps_sigma(self):
        err = numpy.linalg.norm(self.est - self.truth, axis=1)
        rmse = math.sqrt(numpy.mean(err ** 2))
        # NEES of the 2-D position: ~2 for a consistent filter; the filter must not be
        # overconfident (the chi-square 99 % bound holds on >= 95 % of ticks).
        nees = [float(d @ numpy.linalg.solve(xy_cov(t.messages['ekf/odom'].pose.covariance), d))
                for d, t in zip(self.est - self.truth, self.ticks)]
        rospy.loginfo('ekf_with_sim: position RMSE %.4f m (max %.4f m) over %d ticks, '
                      'GPS sigma %.3f m; xy NEES mean %.2f, %.1f %% < %.2f',
                      rmse, err.max(), len(err), self.gps_sigma, numpy.mean(nees),
                      100.0 * numpy.mean(numpy.array(nees) < CHI2_2DOF_99), CHI2_2DOF_99)
        self.assertLess(rmse, self.gps_sigma / 2.0)
        self.assertGreaterEqual(numpy.mean(numpy.array(nees) < CHI2_2DOF_99), 0.95)

    def test_3_prediction_horizons_are_1_to_p(self):
        period_ns = int(round(self.period * 1e9))
        for tick in self.ticks:
            pred = tick.messages['ekf/prediction']
            self.assertEqual(stamp_ns(pred.header.stamp), tick.stamp_ns)
            self.assertEqual([s.horizon for s in pred.states],
                             list(range(1, self.horizon + 1)))
            for state in pred.states:
                self.assertEqual(stamp_ns(state.stamp),
                                 tick.stamp_ns + state.horizon * period_ns)
                cov = xy_cov(state.pose.covariance)
                self.assertTrue(numpy.all(numpy.linalg.eigvalsh(cov) > 0), cov)
            # Uncertainty grows with the horizon.
            traces = [numpy.trace(xy_cov(s.pose.covariance)) for s in pred.states]
            self.assertEqual(traces, sorted(traces))

    def test_4_one_step_prediction_matches_next_estimate(self):
        d2, d2_pred = [], []
        for now, nxt in zip(self.ticks[:-1], self.ticks[1:]):
            first = now.messages['ekf/prediction'].states[0]
            odom = nxt.messages['ekf/odom']
            diff = xy(first.pose.pose) - xy(odom.pose.pose)
            cov = xy_cov(first.pose.covariance) + xy_cov(odom.pose.covariance)
            d2.append(float(diff @ numpy.linalg.solve(cov, diff)))
            d2_pred.append(float(diff @ numpy.linalg.solve(xy_cov(first.pose.covariance), diff)))
        d2 = numpy.array(d2)
        inside = numpy.mean(d2 < CHI2_2DOF_99)
        rospy.loginfo('ekf_with_sim: 1-step prediction vs next estimate: squared Mahalanobis '
                      'mean %.3f, median %.3f, max %.2f; %.1f %% of %d below %.2f',
                      d2.mean(), numpy.median(d2), d2.max(), 100.0 * inside, len(d2),
                      CHI2_2DOF_99)
        rospy.loginfo('ekf_with_sim: same under the predicted covariance alone: mean %.3f, '
                      '%.1f %% below %.2f', numpy.mean(d2_pred),
                      100.0 * numpy.mean(numpy.array(d2_pred) < CHI2_2DOF_99), CHI2_2DOF_99)
        self.assertGreaterEqual(inside, 0.95)


if __name__ == '__main__':
    rospy.init_node('test_ekf_with_sim')
    rostest.rosrun(PKG, 'ekf_with_sim', EkfWithSim)
