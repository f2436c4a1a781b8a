#!/usr/bin/env python3
"""learner_node refuses bad inputs at start with exit code 1 and a fatal message naming the
parameter or config key, before its first episode (no episodes.csv row is written)."""
import os
import shutil
import sys
import tempfile
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from learner_process import finish, read_rows, start_learner  # noqa: E402
import stack_process  # noqa: E402

PKG = 'ekf_dqn_system_tests'
EXIT_WITHIN = 60.0  # s of wall time (failure guard only)
RUN = 'run'


class LearnerInputs(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='learner_inputs_')
        self.config_dir = rospy.get_param('/system_tests/config_dir')
        self.config = rospy.get_param('/system_tests/learner_config')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def config_file(self, text):
        path = os.path.join(self.tmp, 'learner.yaml')
        with open(path, 'w') as stream:
            stream.write('extends: %s\n%s' % (self.config, text))
        return path

    def refused(self, name, config=None, extra=(), params=None, files=('datum.yaml',
                                                                       'robot.yaml')):
        """Starts learner `name` as navigation.launch would; returns its fatal message."""
        stack_process.load_private_params(name, self.config_dir, files, params)
        # Python lists every module it imports on stderr: the refusal comes before torch's
        # (over a second of CPU), so a bad input is refused at once.
        code, out = finish(start_learner(name, config or self.config, self.tmp, RUN,
                                         extra=extra, env={'PYTHONPROFILEIMPORTTIME': '1'}),
                           EXIT_WITHIN)
        self.assertEqual(code, 1, out[-3000:])
        fatal = [line for line in out.splitlines() if 'learner stopped' in line]
        self.assertTrue(fatal, out[-3000:])
        imported = [line.rsplit('|', 1)[1].strip() for line in out.splitlines()
                    if line.startswith('import time:')]
        self.assertIn('rospy', imported)
        self.assertNotIn('torch', imported)
        self.assertEqual(read_rows(os.path.join(self.tmp, RUN, 'episodes.csv')), [])
        self.assertNotIn('episode 1/', out)
        rospy.loginfo('learner_inputs: %s', fatal[-1])
        return fatal[-1]

    def test_misspelled_parameter(self):
        message = self.refused('learner_typo', extra=['_step_timout:=3.0'])
        self.assertIn('~step_timout', message)
        self.assertIn('unknown', message)

    def test_misspelled_nested_parameter(self):
        message = self.refused('learner_typo_robot', params={'robot/wheel_radus': 0.1})
        self.assertIn('~robot/wheel_radus', message)

    def test_bad_overrides_name_the_launch_argument_not_the_config(self):
        for name, arg, value in (('learner_seed', 'seed', -5),
                                 ('learner_episodes', 'episodes', -1)):
            message = self.refused(name, extra=['_%s:=%d' % (arg, value)])
            self.assertIn('~%s (navigation.launch %s:=)' % (arg, arg), message)
            self.assertNotIn('learner_smoke.yaml', message)

    def test_mistyped_timeout_and_incomplete_datum(self):
        message = self.refused('learner_timeout', extra=['_connect_timeout:=soon'])
        self.assertIn('~connect_timeout', message)
        message = self.refused('learner_datum', files=(),
                               params={'datum': {'latitude': 40.0, 'longitude': -3.0}})
        self.assertIn('~datum/altitude', message)

    def test_action_beyond_max_wheel_speed(self):
        config = self.config_file('actions: [[3.0, 3.0], [7.0, 1.0], [1.0, 1.5]]\n')
        message = self.refused('learner_actions', config=config)
        self.assertIn("'actions[1]'", message)
        self.assertIn('max_wheel_speed', message)

    def test_prediction_horizon_beyond_the_ekfs(self):
        rospy.set_param('/ekf/prediction/horizon', 2)
        try:
            config = self.config_file('features: {prediction_horizon: 3}\n')
            message = self.refused('learner_horizon', config=config)
        finally:
            rospy.delete_param('/ekf/prediction/horizon')
        self.assertIn("'features.prediction_horizon'", message)
        self.assertIn('/ekf/prediction/horizon', message)


if __name__ == '__main__':
    rospy.init_node('test_learner_inputs')
    rostest.rosrun(PKG, 'learner_inputs', LearnerInputs)
