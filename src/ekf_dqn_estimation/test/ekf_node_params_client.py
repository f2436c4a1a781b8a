#!/usr/bin/python3
"""rostest client: ekf_node rejects wrongly typed and out-of-range parameters.

Each case starts ekf_node in a subprocess (own node name, private parameters from the
command line) and expects a prompt non-zero exit, not a crash, with the resolved
parameter name and what it must be in the output.
"""
import subprocess
import sys
import unittest

import roslib.packages
import rospy
import rostest

TIMEOUT = 15.0
# What `rosrun ekf_dqn_estimation ekf_node` runs, found once: rosrun would look it up again
# for every case, in four catkin_find processes.
EKF_NODE = roslib.packages.find_node('ekf_dqn_estimation', 'ekf_node')[0]


class ParamsClient(unittest.TestCase):

    def run_node(self, name, *params):
        cmd = [EKF_NODE, '__name:=' + name] + list(params)
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=TIMEOUT, universal_newlines=True)
        except subprocess.TimeoutExpired:
            self.fail('ekf_node %s still running after %.0f s: the bad parameter was '
                      'accepted' % (' '.join(params), TIMEOUT))
        return p.returncode, p.stdout

    # The parameters that have no default (config/ekf.yaml and config/datum.yaml set them).
    REQUIRED = {'prediction/period': '0.1', 'datum': 'auto'}

    def check(self, case, param, value, expect):
        name = 'ekf_bad_params_%d' % case
        given = dict(self.REQUIRED)
        if value is None:
            del given[param]
        else:
            given[param] = value
        rc, out = self.run_node(name, *['_%s:=%s' % kv for kv in given.items()])
        self.assertEqual(rc, 1, 'exit code %d (134 = abort), output:\n%s' % (rc, out))
        self.assertIn('/%s/%s' % (name, param), out)
        self.assertIn(expect, out)
        self.assertIn('FATAL', out)

    def test_wrong_type_integer_given_as_double(self):
        self.check(1, 'prediction/horizon', '2.0', 'must be an integer')

    def test_wrong_type_quoted_number(self):
        self.check(2, 'gps/gate', '"13.82"', 'must be a number')

    def test_wrong_type_bool(self):
        self.check(3, 'publish_tf', '1', 'must be a bool')

    def test_out_of_range_gate(self):
        self.check(4, 'imu/rate_gate', '-1.0', 'must be > 0')

    def test_out_of_range_horizon(self):
        self.check(5, 'prediction/horizon', '0', 'must be >= 1')

    def test_out_of_range_sigma(self):
        self.check(6, 'wheel_odom/v_sigma', '-0.1', 'must be >= 0')

    def test_out_of_range_period(self):
        self.check(7, 'prediction/period', '0', 'must be > 0')

    def test_misspelled_parameter_is_named(self):
        self.check(8, 'gps/sigma_horizonal', '1.0', 'unknown parameter')

    def test_period_is_required(self):
        self.check(9, 'prediction/period', None, 'must be set')

    def test_datum_is_required(self):
        self.check(10, 'datum', None, 'must be set')

    def test_period_from_a_parameter_that_is_unset(self):
        self.check(11, 'prediction/period', '/no_simulator/control_period', 'which is not set')


if __name__ == '__main__':
    rospy.init_node('ekf_node_params_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_params', ParamsClient, sys.argv)
