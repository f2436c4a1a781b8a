#!/usr/bin/python3
"""rostest client: safety_node, started as a child process with a missing, unreadable or
wrong-shape model or a bad parameter, exits 1 with a FATAL message saying what is wrong."""
import os
import subprocess
import tempfile
import unittest

import roslib.packages
import rospy
import rostest

HERE = os.path.dirname(os.path.realpath(__file__))
MODEL = os.path.join(HERE, '..', 'models', 'person_near.yaml')


def model_yaml(onnx):
    """A copy of the committed description pointing at another ONNX file."""
    with open(MODEL) as f:
        text = f.read().replace('onnx: person_near.onnx', 'onnx: %s' % onnx, 1)
    fd, path = tempfile.mkstemp(suffix='.yaml')
    with os.fdopen(fd, 'w') as f:
        f.write(text)
    return path


class BadStart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_start_client')
        cls.binary = roslib.packages.find_node('ekf_dqn_safety', 'safety_node')[0]

    def run_node(self, name, params, timeout=30):
        ns = '/' + name + '/'
        for key, value in params.items():
            rospy.set_param(ns + key, value)
        try:
            p = subprocess.run([self.binary, '__name:=' + name], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=timeout)
            return p.returncode, p.stdout.decode(errors='replace')
        except subprocess.TimeoutExpired as e:
            return None, (e.stdout or b'').decode(errors='replace')
        finally:
            rospy.delete_param(ns.rstrip('/'))

    def expect_fatal(self, name, params, words):
        code, out = self.run_node(name, params)
        self.assertEqual(code, 1, out)
        self.assertIn('FATAL', out)
        self.assertIn('/' + name + ': ', out)
        self.assertIn(words, out)

    def test_missing_model_file(self):
        self.expect_fatal('no_model', {'model': '/nonexistent/person_near.yaml'},
                          'cannot be read')

    def test_missing_onnx(self):
        self.expect_fatal('no_onnx', {'model': model_yaml('/nonexistent.onnx')},
                          'does not exist')

    def test_unreadable_onnx(self):
        fd, junk = tempfile.mkstemp(suffix='.onnx')
        with os.fdopen(fd, 'w') as f:
            f.write('not a network')
        self.expect_fatal('junk_onnx', {'model': model_yaml(junk)}, 'cannot be read as ONNX')

    def test_wrong_shape_model(self):
        onnx = os.path.join(HERE, 'fixtures', 'three_channel.onnx')
        self.expect_fatal('rgb_only', {'model': model_yaml(onnx)}, 'does not take a 1x4x60x80')

    def test_misspelled_parameter(self):
        self.expect_fatal('typo', {'model': MODEL, 'treshold': 0.4}, 'unknown parameter')

    def test_wrong_type_and_range(self):
        self.expect_fatal('type', {'model': MODEL, 'clear_frames': 2.5}, 'must be an int')
        self.expect_fatal('range', {'model': MODEL, 'threshold': 1.5}, 'threshold must be')

    def test_good_model_starts(self):
        code, out = self.run_node('good', {'model': MODEL}, timeout=5)
        self.assertIsNone(code, 'the node exited:\n' + out)  # still running: killed at 5 s


if __name__ == '__main__':
    rostest.rosrun('ekf_dqn_safety', 'bad_start', BadStart)
