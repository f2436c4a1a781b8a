#!/usr/bin/env python3
"""Record, then replay: the simulator's sensors of a scripted lockstep drive go into a rosbag
(written by the client with the rosbag API, message time = stamp); with the simulator
stopped, `rosbag play --clock` feeds them to a fresh ekf_node in event mode, whose final
pose must match the recorded ground truth and which must accept (almost) every message."""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rosbag
import rosgraph
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from lockstep_driver import (LockstepDriver, load_targets, scripted_route,  # noqa: E402
                             stamp_ns, yaw_of, wrap)
import stack_process  # noqa: E402

PKG = 'ekf_dqn_system_tests'
SEED = 5
MAX_TICKS = 400
BAG_PREFIX = '/bag/'
# Topics written to the bag (relative names as the manifest spells them), and which
# ekf_node input each one feeds.
RECORDED = ('initialpose', 'gps/fix', 'imu/data', 'wheel_odom', 'sonar', 'ground_truth/odom')
EKF_INPUTS = {'initialpose': 'initialpose', 'gps': 'gps/fix', 'imu': 'imu/data',
              'wheel_odom': 'wheel_odom', 'cmd_vel': 'nav/cmd_vel'}
POSITION_TOLERANCE = 0.3   # m, final replayed EKF position vs ground truth
YAW_TOLERANCE = 0.15       # rad
MIN_ACCEPTED = 0.95        # share of each input the replayed EKF must accept
PLAY_RATE = 10.0   # x real time: ticks 10 ms of wall time apart
WALL_TIMEOUT = 40.0


def wait_for(predicate, timeout, step=0.05):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return predicate()


def subscribed(node, topic):
    _, subscribers, _ = rosgraph.Master('/test_ekf_bag').getSystemState()
    return any(t == topic and node in nodes for t, nodes in subscribers)


class EkfBag(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='ekf_bag_')
        cls.config_dir = rospy.get_param('/system_tests/config_dir')
        world = rospy.get_param('/system_tests/world_file')
        cls.sim = cls.replay = None
        cls.odoms = []
        cls.diagnostics = None
        cls.lock = threading.Lock()
        try:
            cls._record(world)
            cls._replay()
        except Exception:
            cls._cleanup()
            raise

    @classmethod
    def _record(cls, world):
        cls.sim = stack_process.start_simulator('simulator', cls.config_dir, world,
                                                os.path.join(cls.tmp, 'simulator.log'))
        driver = LockstepDriver(with_ekf=False)
        driver.connect()
        ticks = driver.drive(SEED, scripted_route(load_targets(world)), MAX_TICKS)
        driver.close()
        # Stop the simulator before the replay: it owns /clock while it lives.
        stack_process.stop(cls.sim)
        cls.ticks = ticks
        cls.truth = {t.stamp_ns: t.messages['ground_truth/odom'] for t in ticks}
        cls.counts = {topic: 0 for topic in RECORDED + ('nav/cmd_vel', 'mission/status')}
        commands = {stamp_ns(c.header.stamp): c for c in driver.commands}
        cls.bag_path = os.path.join(cls.tmp, 'drive.bag')
        with rosbag.Bag(cls.bag_path, 'w') as bag:
            for tick in ticks:
                when = rospy.Time(tick.stamp_ns // 10**9, tick.stamp_ns % 10**9)
                for topic in RECORDED:
                    if topic in tick.messages:
                        bag.write(BAG_PREFIX + topic, tick.messages[topic], when)
                        cls.counts[topic] += 1
                bag.write(BAG_PREFIX + 'mission/status', tick.status, when)
                cls.counts['mission/status'] += 1
                if tick.stamp_ns in commands:
                    bag.write(BAG_PREFIX + 'nav/cmd_vel', commands[tick.stamp_ns], when)
                    cls.counts['nav/cmd_vel'] += 1

    @classmethod
    def _replay(cls):
        remaps = ['%s:=%s' % (name, BAG_PREFIX.lstrip('/') + name)
                  for name in ('initialpose', 'gps/fix', 'imu/data', 'wheel_odom')]
        remaps += ['ekf/odom:=replay/ekf/odom', 'ekf/prediction:=replay/ekf/prediction',
                   'diagnostics:=replay/diagnostics', '/tf:=replay/tf']
        subs = [rospy.Subscriber('replay/ekf/odom', Odometry, cls._on_odom, queue_size=5000),
                rospy.Subscriber('replay/diagnostics', DiagnosticArray, cls._on_diagnostics,
                                 queue_size=10)]
        cls.replay = stack_process.start_ekf(
            'ekf_replay', cls.config_dir, os.path.join(cls.tmp, 'ekf_replay.log'), mode='event',
            extra={'publish_tf': False, 'diagnostics_period': 0.2}, remaps=remaps,
            command_topic=BAG_PREFIX.lstrip('/') + 'nav/cmd_vel')
        for topic in ('gps/fix', 'imu/data', 'wheel_odom', 'initialpose', 'nav/cmd_vel'):
            if not wait_for(lambda: subscribed('/ekf_replay', BAG_PREFIX + topic), 20.0):
                raise AssertionError('ekf_replay did not subscribe %s%s:\n%s' % (
                    BAG_PREFIX, topic, stack_process.read_log(cls.replay)[-2000:]))
        if not wait_for(lambda: subs[0].get_num_connections() > 0, 10.0):
            raise AssertionError('replay/ekf/odom not connected')
        play = subprocess.run(['rosbag', 'play', '--clock', '-q', '-d', '1', '-r', str(PLAY_RATE),
                               cls.bag_path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=WALL_TIMEOUT)
        if play.returncode != 0:
            raise AssertionError('rosbag play failed (%d): %s' % (play.returncode, play.stdout))
        # Every message reached the filter once its diagnostics count them all.
        wanted = {'gps': cls.counts['gps/fix'], 'imu': cls.counts['imu/data'],
                  'wheel_odom': cls.counts['wheel_odom']}
        wait_for(lambda: all(cls.counter(name, 'received') == n for name, n in wanted.items()),
                 10.0)
        last = cls.ticks[-1].stamp_ns
        wait_for(lambda: cls.odoms and stamp_ns(cls.odoms[-1].header.stamp) >= last, 5.0)
        time.sleep(0.5)  # one more diagnostics period after the last output
        for sub in subs:
            sub.unregister()
        stack_process.stop(cls.replay)

    @classmethod
    def _on_odom(cls, msg):
        with cls.lock:
            cls.odoms.append(msg)

    @classmethod
    def _on_diagnostics(cls, msg):
        with cls.lock:
            cls.diagnostics = {s.name: {kv.key: int(kv.value) for kv in s.values}
                               for s in msg.status}

    @classmethod
    def counter(cls, name, key):
        with cls.lock:
            return (cls.diagnostics or {}).get('ekf_node: ' + name, {}).get(key, -1)

    @classmethod
    def _cleanup(cls):
        for proc in (cls.sim, cls.replay):
            stack_process.stop(proc)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def tearDownClass(cls):
        cls._cleanup()

    def test_0_bag_holds_the_drive(self):
        self.assertGreaterEqual(len(self.ticks), 300)
        with rosbag.Bag(self.bag_path) as bag:
            info = bag.get_type_and_topic_info().topics
        for topic, count in self.counts.items():
            self.assertEqual(info[BAG_PREFIX + topic].message_count, count, topic)
        self.assertEqual(self.counts['mission/status'], len(self.ticks))
        self.assertEqual(self.counts['gps/fix'], (len(self.ticks) + 1) // 2)  # 5 Hz
        self.assertEqual(self.counts['initialpose'], 1)

    def test_1_final_pose_matches_ground_truth(self):
        self.assertTrue(self.odoms, 'the replayed ekf_node published nothing')
        final = max(self.odoms, key=lambda m: stamp_ns(m.header.stamp))
        stamp = stamp_ns(final.header.stamp)
        self.assertEqual(stamp, self.ticks[-1].stamp_ns, 'last output is not at the last tick')
        truth = self.truth[stamp].pose.pose
        est = final.pose.pose
        dxy = math.hypot(est.position.x - truth.position.x, est.position.y - truth.position.y)
        dyaw = abs(wrap(yaw_of(est.orientation) - yaw_of(truth.orientation)))
        on_ticks = [m for m in self.odoms if stamp_ns(m.header.stamp) in self.truth]
        errors = [math.hypot(m.pose.pose.position.x
                             - self.truth[stamp_ns(m.header.stamp)].pose.pose.position.x,
                             m.pose.pose.position.y
                             - self.truth[stamp_ns(m.header.stamp)].pose.pose.position.y)
                  for m in on_ticks]
        rmse = math.sqrt(sum(e * e for e in errors) / len(errors))
        rospy.loginfo('ekf_bag: %d ticks replayed at x%.0f; final error %.4f m, yaw %.4f rad '
                      '(tolerance %.2f m, %.2f rad); %d outputs, RMSE %.4f m over the %d at '
                      'tick stamps', len(self.ticks), PLAY_RATE, dxy, dyaw, POSITION_TOLERANCE,
                      YAW_TOLERANCE, len(self.odoms), rmse, len(on_ticks))
        self.assertLess(dxy, POSITION_TOLERANCE)
        self.assertLess(dyaw, YAW_TOLERANCE)
        self.assertLess(rmse, POSITION_TOLERANCE)

    def test_2_replayed_ekf_accepted_its_inputs(self):
        self.assertIsNotNone(self.diagnostics, 'no diagnostics from the replayed ekf_node')
        expected = {'initialpose': self.counts['initialpose'], 'gps': self.counts['gps/fix'],
                    'imu': self.counts['imu/data'], 'wheel_odom': self.counts['wheel_odom'],
                    'cmd_vel': self.counts['nav/cmd_vel']}
        report = {name: (self.counter(name, 'received'), self.counter(name, 'accepted'))
                  for name in expected}
        rejected = {name: {k: v for k, v in self.diagnostics['ekf_node: ' + name].items()
                           if k.startswith('rejected') and v}
                    for name in expected}
        rospy.loginfo('ekf_bag: (received, accepted) per input: %s; rejected: %s; in the bag: '
                      '%s', report, {k: v for k, v in rejected.items() if v}, expected)
        for name, count in expected.items():
            received, accepted = report[name]
            self.assertEqual(received, count, '%s: %s' % (name, self.diagnostics))
            self.assertGreaterEqual(accepted, MIN_ACCEPTED * count,
                                    '%s: %s' % (name, self.diagnostics))


if __name__ == '__main__':
    rospy.init_node('test_ekf_bag')
    rostest.rosrun(PKG, 'ekf_bag', EkfBag)
