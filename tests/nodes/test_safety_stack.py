#!/usr/bin/env python3
"""Simulator + EKF + safety node + learner in lockstep: two episodes, every topic of the
contract carries data, episodes.csv records the safety node's braking, and no ground truth
reaches the learner, the EKF or the safety node (neither a ground-truth topic nor an exact
initialpose)."""
import math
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
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from learner_process import finish, read_rows, start_learner  # noqa: E402

PKG = 'ekf_dqn_system_tests'
CONTRACT_TOPICS = ('/clock', 'gps/fix', 'imu/data', 'wheel_odom', 'sonar',
                   'camera/rgb/image_raw', 'camera/depth/image_raw', 'camera/rgb/camera_info',
                   'ground_truth/odom', 'mission/status', 'initialpose', 'ekf/odom',
                   'ekf/prediction', 'nav/cmd_vel', 'cmd_vel', 'safety/status',
                   'learner/episode', 'tf', 'tf_static')
EPISODES = 2
# Topics that carry the simulator's truth, for logging and metrics only.
GROUND_TRUTH = ('/ground_truth/odom', '/ground_truth/people')
# What each node reads (docs/architecture.md); anything else is a new input to justify.
# mission/status carries the reward's progress and the contact metrics as well as the tick
# manifest: the learner takes its reward and episode state from it, the EKF and the safety
# node only the manifest.
INPUTS = {
    '/learner': {'/clock', '/mission/status', '/gps/fix', '/imu/data', '/wheel_odom',
                 '/initialpose', '/ekf/prediction', '/sonar', '/safety/status'},
    '/ekf': {'/clock', '/mission/status', '/gps/fix', '/imu/data', '/wheel_odom',
             '/initialpose', '/cmd_vel', '/tf', '/tf_static'},
    '/safety': {'/clock', '/mission/status', '/camera/rgb/image_raw', '/camera/depth/image_raw',
                '/sonar', '/nav/cmd_vel'},
}


class SafetyStack(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('safety_stack_client')
        cls.counts = {t: 0 for t in CONTRACT_TOPICS}
        cls.lock = threading.Lock()
        cls.subs = [rospy.Subscriber(t, rospy.AnyMsg, cls.count, callback_args=t)
                    for t in CONTRACT_TOPICS]
        cls.starts, cls.truth = {}, {}
        # rospy shares one connection per topic, so these get the AnyMsg of the counters.
        cls.subs += [
            rospy.Subscriber('initialpose', rospy.AnyMsg, cls.keep,
                             callback_args=(cls.starts, PoseWithCovarianceStamped)),
            rospy.Subscriber('ground_truth/odom', rospy.AnyMsg, cls.keep,
                             callback_args=(cls.truth, Odometry))]
        # The first episode's tick 0 comes as soon as the learner resets the simulator, and
        # ground truth is not latched: be connected before the learner starts.
        deadline = time.monotonic() + 60.0
        while any(sub.get_num_connections() == 0 for sub in cls.subs[-2:]) and \
                time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        cls.subscriptions = {}
        cls.watching = True
        watcher = threading.Thread(target=cls.watch_subscriptions, daemon=True)
        watcher.start()
        cls.root = tempfile.mkdtemp(prefix='safety_stack_')
        proc = start_learner('learner', rospy.get_param('/learner_config'), cls.root, 'run',
                             safety=True)
        cls.code, cls.log = finish(proc, 200.0)
        cls.watching = False
        watcher.join()
        time.sleep(0.5)  # wall time: the simulator's clock stops with the learner
        cls.rows = read_rows(os.path.join(cls.root, 'run', 'episodes.csv'))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    @classmethod
    def keep(cls, raw, args):
        by_stamp, msg_type = args
        msg = msg_type().deserialize(raw._buff)
        with cls.lock:
            by_stamp[msg.header.stamp.to_nsec()] = msg

    @classmethod
    def watch_subscriptions(cls):
        """Every topic each node subscribes to while the learner runs (it is gone after)."""
        master = rosgraph.Master('/safety_stack_watch')
        while cls.watching:
            _, subscribers, _ = master.getSystemState()
            for topic, nodes in subscribers:
                for node in nodes:
                    cls.subscriptions.setdefault(node, set()).add(topic)
            time.sleep(0.2)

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

    def test_no_ground_truth_topic_reaches_learner_ekf_or_safety_node(self):
        for node, allowed in INPUTS.items():
            seen = self.subscriptions.get(node, set())
            self.assertTrue(seen, '%s was never seen subscribing: %s' % (node, self.subscriptions))
            self.assertFalse(seen & set(GROUND_TRUTH), (node, sorted(seen)))
            self.assertLessEqual(seen, allowed, '%s reads %s beyond its documented inputs'
                                 % (node, sorted(seen - allowed)))
        # The check can fail: ground truth was there to be read.
        self.assertTrue(self.truth)

    def test_initialpose_is_not_the_true_start(self):
        # One per episode, each stamped like the tick-0 ground truth it must not equal.
        self.assertGreaterEqual(len(self.starts), EPISODES)
        for stamp, start in self.starts.items():
            truth = self.truth.get(stamp)
            self.assertIsNotNone(truth, 'no ground truth stamped like initialpose %d' % stamp)
            p, q = start.pose.pose.position, truth.pose.pose.position
            error = math.hypot(p.x - q.x, p.y - q.y)
            self.assertGreater(error, 0.0, 'initialpose at %d is the exact start' % stamp)
            self.assertLess(error, 0.5)  # a 0.05 m sigma, not a wrong pose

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
