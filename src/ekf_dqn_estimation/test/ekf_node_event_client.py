#!/usr/bin/python3
"""rostest client: event mode applies measurements in stamp order across topics.

Publishes wheel odometry and IMU with the IMU topic lagging behind (within the reorder
window), one message older than the window, one NaN, and checks the diagnostics counters
and that ekf/odom comes out in stamp order, one per accepted measurement. Then messages
with invalid quaternions (default-constructed) must be counted, not crash the node.

Deterministic on a loaded machine: ROS 1 does not order messages across topics (and
rospy writes each connection from its own thread), so the client publishes one step at a
time and waits until the node's diagnostics (every 20 ms here) show it received that
step. The stamp lag between the topics is then all the node ever sees, and the wall-clock
flush (event/flush_timeout, 2 s here) can only fire once input has really stopped.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from ekf_dqn_msgs.srv import ResetFilter, ResetFilterRequest
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu
from tf2_msgs.msg import TFMessage

N = 40
STEP_NS = 10000000  # 10 ms of message time between samples


def stamp(k):
    return rospy.Time(50, 0) + rospy.Duration(0, k * STEP_NS)


class EventClient(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.odom = []
        self.counters = {}
        self.window = rospy.get_param('/ekf_node/event/reorder_window')
        self.flush_timeout = rospy.get_param('/ekf_node/event/flush_timeout')
        self.assertLessEqual(rospy.get_param('/ekf_node/diagnostics_period'), 0.05)
        self.assertGreaterEqual(self.flush_timeout, 1.0)
        self.odom_pub = rospy.Publisher('wheel_odom', Odometry, queue_size=1000)
        self.imu_pub = rospy.Publisher('imu/data', Imu, queue_size=1000)
        self.cmd_pub = rospy.Publisher('cmd_vel', TwistStamped, queue_size=1000)
        self.init_pub = rospy.Publisher('initialpose', PoseWithCovarianceStamped,
                                        queue_size=10)
        self.odom_sub = rospy.Subscriber('ekf/odom', Odometry, self.on_odom, queue_size=1000)
        self.tf = []
        self.tf_sub = rospy.Subscriber('/tf', TFMessage, self.on_tf, queue_size=1000)
        rospy.Subscriber('diagnostics', DiagnosticArray, self.on_diag, queue_size=100)
        pubs = (self.odom_pub, self.imu_pub, self.cmd_pub, self.init_pub)
        self.wait_for(lambda: all(p.get_num_connections() > 0 for p in pubs) and
                      self.odom_sub.get_num_connections() > 0 and
                      self.tf_sub.get_num_connections() > 0 and self.counters,
                      30.0, 'ekf_node connections')

    def on_odom(self, msg):
        with self.lock:
            self.odom.append(msg)

    def on_tf(self, msg):
        with self.lock:
            self.tf += [t.header.stamp for t in msg.transforms if t.child_frame_id == 'odom']

    def on_diag(self, msg):
        with self.lock:
            for s in msg.status:
                for kv in s.values:
                    self.counters[(s.name.replace('ekf_node: ', ''), kv.key)] = int(kv.value)

    def count(self, name, key):
        return self.counters.get((name, key), 0)

    def wait_received(self, odom, imu, cmd=0):
        """Until the node has taken in this many messages per topic (paces the client)."""
        self.wait_for(lambda: self.count('wheel_odom', 'received') >= odom and
                      self.count('imu', 'received') >= imu and
                      self.count('cmd_vel', 'received') >= cmd, 30.0,
                      'ekf_node to receive %d odom, %d imu, %d cmd_vel' % (odom, imu, cmd))

    def wait_for(self, condition, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.01)
        self.fail('timed out waiting for ' + what)

    def wheel_odom(self, k):
        m = Odometry()
        m.header.stamp = stamp(k)
        m.pose.pose.orientation.w = 1.0
        m.twist.twist.linear.x = 0.3
        m.twist.covariance[0] = m.twist.covariance[35] = 4e-4
        return m

    def imu(self, k, rate=0.0):
        m = Imu()
        m.header.stamp = stamp(k)
        m.orientation.w = 1.0
        m.orientation_covariance[0] = -1.0
        m.angular_velocity.z = rate
        m.angular_velocity_covariance[8] = 1e-4
        return m

    def test_event_stream(self):
        lag = max(1, int(0.5 * self.window * 1e9) // STEP_NS)  # IMU lags by half the window
        cmd = TwistStamped()
        cmd.header.stamp = stamp(0)
        cmd.twist.linear.x = 0.3
        self.cmd_pub.publish(cmd)
        self.wait_received(0, 0, 1)
        imu_sent = 0
        for k in range(N):
            self.odom_pub.publish(self.wheel_odom(k))
            if k >= lag:
                self.imu_pub.publish(self.imu(k - lag, float('nan') if k - lag == 7 else 0.0))
                imu_sent += 1
            self.wait_received(k + 1, imu_sent)
        for k in range(N - lag, N):
            self.imu_pub.publish(self.imu(k))
        self.wait_received(N, N)
        # Far older than the window: stale whatever the flush timer has done by now.
        self.imu_pub.publish(self.imu(0))

        def done():
            return self.count('imu', 'received') == N + 1 and \
                self.count('imu', 'rejected_stale') == 1 and \
                self.count('wheel_odom', 'accepted') == N and \
                self.count('imu', 'accepted') + self.count('imu', 'rejected_invalid') == N
        self.wait_for(done, self.flush_timeout + 20.0, 'all measurements applied')
        c = dict(self.counters)
        self.assertEqual(c[('imu', 'accepted')], N - 1)
        self.assertEqual(c[('imu', 'rejected_invalid')], 1)
        self.assertEqual(c[('imu', 'rejected_outlier')], 0)
        self.assertEqual(c[('wheel_odom', 'rejected_stale')], 0)
        self.assertEqual(c[('cmd_vel', 'accepted')], 1)
        self.wait_for(lambda: len(self.odom) >= 2 * N - 1, 10.0, 'ekf/odom of every measurement')
        time.sleep(0.2)  # anything extra the node would publish arrives meanwhile
        with self.lock:
            stamps = [o.header.stamp for o in self.odom]
        self.assertEqual(len(stamps), 2 * N - 1, 'one ekf/odom per accepted measurement')
        self.assertEqual(stamps, sorted(stamps))
        # Odometry and IMU share their stamps: map -> odom still goes out once per stamp
        # (a repeated one is tf2's TF_REPEATED_DATA warning in every listener).
        with self.lock:
            tf_stamps = list(self.tf)
        self.assertEqual(len(tf_stamps), len(set(tf_stamps)), 'map -> odom repeated a stamp')
        self.assertEqual(set(tf_stamps), set(stamps))
        last = self.odom[-1]
        self.assertAlmostEqual(last.twist.twist.linear.x, 0.3, places=3)
        self.assertGreater(last.pose.pose.position.x, 0.0)

        # Invalid quaternions (all-zero: default-constructed messages) are rejected and
        # counted; the node must survive them and keep publishing.
        self.odom_pub.publish(Odometry())      # stamp 0: pose invalid, twist stale
        self.init_pub.publish(PoseWithCovarianceStamped())
        bad_imu = self.imu(N + 5)
        bad_imu.orientation.w = float('nan')
        bad_imu.orientation_covariance[0] = 0.01  # claims an orientation
        self.imu_pub.publish(bad_imu)
        self.wait_for(lambda: self.count('wheel_odom', 'rejected_invalid') == 1 and
                      self.count('initialpose', 'rejected_invalid') == 1 and
                      self.count('imu', 'rejected_invalid') == 2, 20.0,
                      'invalid quaternions counted')
        rospy.wait_for_service('ekf/reset', 10.0)
        req = ResetFilterRequest()
        req.use_initial_pose = True  # orientation all zero
        res = rospy.ServiceProxy('ekf/reset', ResetFilter)(req)
        self.assertFalse(res.success)
        self.assertIn('quaternion', res.message)
        self.odom_pub.publish(self.wheel_odom(N + 10))
        self.wait_for(lambda: any(o.header.stamp == stamp(N + 10) for o in self.odom),
                      self.flush_timeout + 20.0, 'ekf/odom after the invalid messages')
        self.assertEqual(self.count('filter', 'callback_errors'), 0)
        self.assertEqual(self.count('filter', 'resets'), 0)


if __name__ == '__main__':
    rospy.init_node('ekf_node_event_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_event', EventClient, sys.argv)
