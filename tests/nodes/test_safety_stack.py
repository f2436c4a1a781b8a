#!/usr/bin/env python3
"""Simulator + EKF + safety node + learner in lockstep: two episodes, every topic of the
contract carries data, and episodes.csv records the safety node's braking."""
import os
import shutil
import sys
import tempfile
import threading
import time
import unittest

import rosgraph
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from learner_process import finish, read_rows, start_learner  # noqa: E402

PKG = 'ekf_dqn_system_tests'
CONTRACT_TOPICS = ('/clock', 'gps/fix', 'imu/data', 'wheel_odom', 'sonar',
                   'camera/rgb/image_raw', 'camera/depth/image_raw', 'camera/rgb/camera_info',
                   'ground_truth/odom', 'mission/status', 'initialpose', 'ekf/odom',
                   'ekf/prediction', 'nav/cmd_vel', 'cmd_vel', 'safety/status',
                   'learner/episode', 'tf', 'tf_static')
EPISODES = 2


class SafetyStack(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('safety_stack_client')
        cls.counts = {t: 0 for t in CONTRACT_TOPICS}
        cls.lock = threading.Lock()
        cls.subs = [rospy.Subscriber(t, rospy.AnyMsg, cls.count, callback_args=t)
                    for t in CONTRACT_TOPICS]
        cls.root = tempfile.mkdtemp(prefix='safety_stack_')
        proc = start_learner('learner', rospy.get_param('/learner_config'), cls.root, 'run',
                             safety=True)
        cls.code, cls.log = finish(proc, 200.0)
        time.sleep(0.5)  # wall time: the simulator's clock stops with the learner
        cls.rows = read_rows(os.path.join(cls.root, 'run', 'episodes.csv'))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    @classmethod
    def count(cls, _msg, topic):
        with cls.lock:
            cls.counts[topic] += 1

    def test_learner_completes_two_episodes(self):
        self.assertEqual(self.code, 0, self.log[-3000:])
        self.assertEqual(len(self.rows), EPISODES)

    def test_every_contract_topic_carries_data(self):
        silent = [t for t, n in self.counts.items() if n == 0]
        self.assertEqual(silent, [], self.counts)

    def test_base_and_ekf_obey_the_gated_command(self):
        _, subscribers, _ = rosgraph.Master(rospy.get_name()).getSystemState()
        subscribers = dict(subscribers)
        self.assertIn('/ekf', subscribers.get('/cmd_vel', []))
        self.assertIn('/simulator', subscribers.get('/cmd_vel', []))
        self.assertEqual(sorted(n for n in subscribers.get('/nav/cmd_vel', [])
                                if n != rospy.get_name()), ['/safety'])

    def test_episodes_record_braking(self):
        for row in self.rows:
            braked, ticks = int(row['safety_braked']), int(row['safety_braked_ticks'])
            self.assertEqual(braked, int(ticks > 0), row)
            self.assertLessEqual(ticks, int(row['steps']))
        # Every command went through the safety node and got a status of its own.
        steps = sum(int(r['steps']) for r in self.rows)
        self.assertGreaterEqual(self.counts['safety/status'], steps)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'safety_stack', SafetyStack)
