#!/usr/bin/python3
"""rostest client: NaN and Inf in every field of every ekf_node input (event mode).

Every float field of wheel_odom, imu/data, gps/fix, initialpose and cmd_vel is set, one
message at a time, to NaN, +Inf and -Inf. A field the node reads must be counted
`rejected_invalid` on its input (once per message); a field it never reads (e.g. the IMU's
linear acceleration, odometry's pose covariance) leaves the message usable. The first fix
(datum auto) is a NaN one and must not become the map origin. Throughout, every message on
every output (ekf/odom, ekf/prediction, ekf/datum, map -> odom on /tf) must be finite, and
no output is suppressed by the node's own guard (the inputs never get that far).

Paced like ekf_node_event_client.py: one message, then wait until the node's diagnostics
(every 20 ms) show it received it, so nothing depends on wall-clock timing.
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from ekf_dqn_msgs.msg import StatePrediction
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, NavSatFix, NavSatStatus
from tf2_msgs.msg import TFMessage

STEP_NS = 10000000  # 10 ms of message time between messages
LAT, LON, ALT = 40.4168, -3.7038, 650.0
BAD = (float('nan'), float('inf'), float('-inf'))


def stamp(k):
    return rospy.Time(50, 0) + rospy.Duration(0, k * STEP_NS)


def float_fields(msg, prefix=''):
    """(path, value) of every float in a message, arrays included ('covariance[3]')."""
    out = []
    for slot in msg.__slots__:
        value = getattr(msg, slot)
        path = prefix + slot
        if isinstance(value, float):
            out.append((path, value))
        elif hasattr(value, '__slots__'):
            out += float_fields(value, path + '.')
        elif isinstance(value, (list, tuple)):
            for i, item in enumerate(value):
                if isinstance(item, float):
                    out.append(('%s[%d]' % (path, i), item))
                elif hasattr(item, '__slots__'):
                    out += float_fields(item, '%s[%d].' % (path, i))
    return out


def set_field(msg, path, value):
    *parents, leaf = path.split('.')
    for p in parents:
        msg = getattr(msg, p)
    if leaf.endswith(']'):
        name, index = leaf[:-1].split('[')
        array = list(getattr(msg, name))
        array[int(index)] = value
        setattr(msg, name, array)
    else:
        setattr(msg, leaf, value)


def odom(k):
    m = Odometry()
    m.header.stamp = stamp(k)
    m.pose.pose.orientation.w = 1.0
    m.twist.covariance = [4e-4 if i in (0, 35) else 0.0 for i in range(36)]
    return m


def imu(k):
    m = Imu()
    m.header.stamp = stamp(k)
    m.orientation.w = 1.0
    m.orientation_covariance = [0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.01]
    m.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
    m.linear_acceleration_covariance = [0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1]
    return m


def fix(k):
    m = NavSatFix()
    m.header.stamp = stamp(k)
    m.status.status = NavSatStatus.STATUS_FIX
    m.latitude, m.longitude, m.altitude = LAT, LON, ALT
    m.position_covariance = [0.0625, 0, 0, 0, 0.0625, 0, 0, 0, 0.25]
    m.position_covariance_type = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
    return m


def initialpose(k):
    m = PoseWithCovarianceStamped()
    m.header.stamp = stamp(k)
    m.pose.pose.orientation.w = 1.0
    m.pose.covariance = [0.01 if i in (0, 7, 35) else 0.0 for i in range(36)]
    return m


def command(k):
    m = TwistStamped()
    m.header.stamp = stamp(k)
    return m


def read_odom(path):
    return path.startswith('pose.pose.') or path in (
        'twist.twist.linear.x', 'twist.twist.angular.z', 'twist.covariance[0]',
        'twist.covariance[5]', 'twist.covariance[30]', 'twist.covariance[35]')


def read_imu(path):
    # In base_link (empty frame_id): z of the rate, the quaternion, and their variances
    # (orientation_covariance[0] is also REP-145's "no orientation" flag).
    return path.startswith('orientation.') or path in (
        'angular_velocity.z', 'angular_velocity_covariance[8]', 'orientation_covariance[0]',
        'orientation_covariance[8]')


def read_fix(path):
    return path in ('latitude', 'longitude', 'altitude', 'position_covariance[0]',
                    'position_covariance[1]', 'position_covariance[3]', 'position_covariance[4]')


def read_command(path):
    return path in ('twist.linear.x', 'twist.angular.z')


# input name (diagnostics), topic, message type, valid message, fields the node reads
INPUTS = (
    ('wheel_odom', 'wheel_odom', Odometry, odom, read_odom),
    ('imu', 'imu/data', Imu, imu, read_imu),
    ('gps', 'gps/fix', NavSatFix, fix, read_fix),
    ('initialpose', 'initialpose', PoseWithCovarianceStamped, initialpose,
     lambda path: True),
    ('cmd_vel', 'cmd_vel', TwistStamped, command, read_command),
)


class BadInputClient(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.counters = {}
        self.outputs = {'ekf/odom': [], 'ekf/prediction': [], 'ekf/datum': [], '/tf': []}
        self.pubs = {topic: rospy.Publisher(topic, msg_type, queue_size=1000)
                     for _, topic, msg_type, _, _ in INPUTS}
        subs = [rospy.Subscriber('ekf/odom', Odometry, self.on_output, 'ekf/odom',
                                 queue_size=1000),
                rospy.Subscriber('ekf/prediction', StatePrediction, self.on_output,
                                 'ekf/prediction', queue_size=1000),
                rospy.Subscriber('ekf/datum', NavSatFix, self.on_output, 'ekf/datum',
                                 queue_size=10),
                rospy.Subscriber('/tf', TFMessage, self.on_tf, queue_size=1000)]
        rospy.Subscriber('diagnostics', DiagnosticArray, self.on_diag, queue_size=100)
        self.wait_for(lambda: all(p.get_num_connections() > 0 for p in self.pubs.values()) and
                      all(s.get_num_connections() > 0 for s in subs) and self.counters,
                      30.0, 'ekf_node connections')

    def on_output(self, msg, topic):
        with self.lock:
            self.outputs[topic].append(msg)

    def on_tf(self, msg):
        with self.lock:
            self.outputs['/tf'] += [t for t in msg.transforms if t.child_frame_id == 'odom']

    def on_diag(self, msg):
        with self.lock:
            for s in msg.status:
                for kv in s.values:
                    self.counters[(s.name.replace('ekf_node: ', ''), kv.key)] = int(kv.value)

    def count(self, name, key):
        with self.lock:
            return self.counters.get((name, key), 0)

    def wait_for(self, condition, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            if condition():
                return
            time.sleep(0.01)
        self.fail('timed out waiting for ' + what)

    def send(self, name, topic, msg):
        """Publishes and waits until the node has received it."""
        before = self.count(name, 'received')
        self.pubs[topic].publish(msg)
        self.wait_for(lambda: self.count(name, 'received') > before, 30.0,
                      '%s to receive a message' % name)

    def assert_all_finite(self):
        with self.lock:
            outputs = {topic: list(msgs) for topic, msgs in self.outputs.items()}
        for topic, msgs in outputs.items():
            for msg in msgs:
                bad = [(p, v) for p, v in float_fields(msg) if not math.isfinite(v)]
                self.assertEqual(bad, [], '%s published non-finite values' % topic)
        return outputs

    def test_every_field_nan_and_inf(self):
        k = 0
        # The first fix, with datum auto: a NaN one must not become the map origin.
        first = fix(k)
        first.latitude = float('nan')
        self.send('gps', 'gps/fix', first)
        self.wait_for(lambda: self.count('gps', 'rejected_invalid') == 1, 10.0,
                      'the NaN first fix counted invalid')
        k += 1
        self.send('gps', 'gps/fix', fix(k))
        self.wait_for(lambda: len(self.outputs['ekf/datum']) == 1, 10.0, 'ekf/datum')
        self.assertAlmostEqual(self.outputs['ekf/datum'][0].latitude, LAT)
        expected_invalid = {name: 0 for name, _, _, _, _ in INPUTS}
        expected_invalid['gps'] = 1
        sent = 0
        for name, topic, _, make, reads in INPUTS:
            for path, _ in float_fields(make(0)):
                if path.startswith('header.'):
                    continue
                for bad in BAD:
                    k += 1
                    msg = make(k)
                    set_field(msg, path, bad)
                    self.send(name, topic, msg)
                    sent += 1
                    if reads(path):
                        expected_invalid[name] += 1
                        want = expected_invalid[name]
                        self.wait_for(lambda: self.count(name, 'rejected_invalid') >= want,
                                      10.0, '%s %s = %r counted invalid' % (name, path, bad))
                    # A good odometry message after each: outputs keep coming.
                    k += 1
                    self.send('wheel_odom', 'wheel_odom', odom(k))
        self.assertGreater(sent, 300)
        # Same-stamp measurements (GPS, IMU, odometry at one stamp) to end with.
        for _ in range(5):
            k += 10
            for name, topic, make in (('gps', 'gps/fix', fix), ('imu', 'imu/data', imu),
                                      ('wheel_odom', 'wheel_odom', odom)):
                self.send(name, topic, make(k))
        final = stamp(k)
        self.wait_for(lambda: any(o.header.stamp == final for o in self.outputs['ekf/odom']),
                      20.0, 'ekf/odom of the last stamp (window flushed)')
        time.sleep(0.2)  # a straggling output would arrive meanwhile
        for name, _, _, _, _ in INPUTS:
            self.assertEqual(self.count(name, 'rejected_invalid'), expected_invalid[name], name)
        self.assertEqual(self.count('filter', 'callback_errors'), 0)
        self.assertEqual(self.count('filter', 'suppressed_non_finite'), 0)
        self.assertEqual(self.count('filter', 'resets'), 0)  # no bad initialpose was taken
        outputs = self.assert_all_finite()
        self.assertGreater(len(outputs['ekf/odom']), 300)
        self.assertEqual(len(outputs['ekf/prediction']), len(outputs['ekf/odom']))
        self.assertGreater(len(outputs['/tf']), 300)
        # One map -> odom per stamp (no TF_REPEATED_DATA).
        tf_stamps = [t.header.stamp for t in outputs['/tf']]
        self.assertEqual(len(tf_stamps), len(set(tf_stamps)))


if __name__ == '__main__':
    rospy.init_node('ekf_node_bad_input_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_bad_input', BadInputClient, sys.argv)
