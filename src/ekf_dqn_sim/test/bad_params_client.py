#!/usr/bin/python3
"""rostest client: simulator_node, started as a child process with the project's config
files and one wrongly typed or out-of-range parameter, prints the resolved parameter name
(ROS_FATAL) and exits with code 1; with the config files alone it runs (control case)."""
import os
import subprocess
import unittest

import roslib.packages
import rosparam
import rospy
import rostest

SIM_FILES = ('sim.yaml', 'robot.yaml', 'sensors.yaml', 'datum.yaml')

# (parameter, bad value, words expected in the message besides the resolved name)
BAD = [
    ('substeps', 5.0, 'must be an integer, got a double'),
    ('max_steps', '600', 'must be an integer, got a string'),
    ('gps/rate', '5', 'must be a number (double), got a string'),
    ('publish_tf', 'true', 'must be a bool, got a string'),
    ('camera/width', 80.5, 'must be an integer, got a double'),
    ('gps/dropout', 1.5, 'must be in [0, 1], got 1.5'),
    ('imu/gyro_sigma', -0.01, 'must be >= 0'),
    ('camera/hfov_deg', 180.0, 'must be in (0, 180) deg'),
    ('sonar/max_range', 0.1, 'must be > sonar/min_range'),
    ('max_steps', -5, 'must be >= 1, got -5'),
    ('gps/sigma_horizonal', 0.3, 'unknown parameter'),
]


class BadParamsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_params_client')
        cls.config_dir = rospy.get_param('~config_dir')
        cls.world_file = rospy.get_param('~world_file')
        cls.binary = roslib.packages.find_node('ekf_dqn_sim', 'simulator_node')[0]

    def run_node(self, name, overrides, drop=None):
        """Runs simulator_node as /name with the config files plus `overrides`, less the
        subtree `drop`; returns (exit code, combined output)."""
        ns = '/' + name + '/'
        for f in SIM_FILES:
            for params, _ in rosparam.load_file(os.path.join(self.config_dir, f),
                                                default_namespace=ns):
                rosparam.upload_params(ns, params)
        rospy.set_param(ns + 'world_file', self.world_file)
        for key, value in overrides.items():
            rospy.set_param(ns + key, value)
        if drop:
            rospy.delete_param(ns + drop)
        try:
            p = subprocess.run([self.binary, '__name:=' + name], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=60)
        finally:
            rospy.delete_param(ns.rstrip('/'))
        return p.returncode, p.stdout.decode(errors='replace')

    def check_bad(self, i, param, value, words):
        name = 'bad_sim_%d' % i
        code, out = self.run_node(name, {param: value})
        self.assertEqual(code, 1, 'exit code %d (a signal if < 0):\n%s' % (code, out))
        self.assertIn('FATAL', out)
        self.assertIn('parameter /%s/%s ' % (name, param), out)
        self.assertIn(words, out)

    def test_datum_is_required(self):
        name = 'bad_sim_no_datum'
        code, out = self.run_node(name, {}, drop='datum')
        self.assertEqual(code, 1, out)
        self.assertIn('parameter /%s/datum/latitude must be set' % name, out)

    def test_config_files_are_accepted(self):
        # Control: the same harness with valid parameters gets as far as the lockstep
        # loop; with nobody sending commands it exits through lockstep_timeout_exit.
        code, out = self.run_node('good_sim', {'wait_for_subscriber': False,
                                               'lockstep_timeout': 0.5,
                                               'lockstep_timeout_exit': True})
        self.assertEqual(code, 3, out)
        self.assertNotIn('FATAL', out)


def _add_case(i, param, value, words):
    def test(self):
        self.check_bad(i, param, value, words)
    label = param.replace('/', '_') + '_' + type(value).__name__
    setattr(BadParamsTest, 'test_bad_%02d_%s' % (i, label), test)


for _i, _case in enumerate(BAD):
    _add_case(_i, *_case)

if __name__ == '__main__':
    rostest.rosrun('ekf_dqn_sim', 'bad_params', BadParamsTest)
