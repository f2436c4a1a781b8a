#!/usr/bin/python3
"""rostest client: event mode applies measurements in stamp order across topics.

Publishes wheel odometry and IMU with the IMU topic lagging behind (within the reorder
window), one message older than the window, one NaN, and checks the diagnostics counters
and that ekf/odom comes out in stamp order, one per accepted measurement.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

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
        self.odom_pub = rospy.Publisher('wheel_odom', Odometry, queue_size=1000)
        self.imu_pub = rospy.Publisher('imu/data', Imu, queue_size=1000)
        self.cmd_pub = rospy.Publisher('cmd_vel', TwistStamped, queue_size=1000)
        rospy.Subscriber('ekf/odom', Odometry, self.on_odom, queue_size=1000)
        rospy.Subscriber('diagnostics', DiagnosticArray, self.on_diag, queue_size=10)
        self.wait_for(lambda: all(p.get_num_connections() > 0 for p in
                                  (self.odom_pub, self.imu_pub, self.cmd_pub)) and self.counters,
                      20.0, 'ekf_node')

    def on_odom(self, msg):
        with self.lock:
            self.odom.append(msg)

    def on_diag(self, msg):
        with self.lock:
            for s in msg.status:
                for kv in s.values:
                    self.counters[(s.name.replace('ekf_node: ', ''), kv.key)] = int(kv.value)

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
        for k in range(N):
            self.odom_pub.publish(self.wheel_odom(k))
            if k >= lag:
                self.imu_pub.publish(self.imu(k - lag, float('nan') if k - lag == 7 else 0.0))
            time.sleep(0.002)
        for k in range(N - lag, N):
            self.imu_pub.publish(self.imu(k))
        time.sleep(0.3)
        self.imu_pub.publish(self.imu(0))  # far older than the window: stale

        def done():
            return self.counters.get(('imu', 'received'), 0) == N + 1 and \
                self.counters.get(('imu', 'rejected_stale'), 0) == 1 and \
                self.counters.get(('wheel_odom', 'accepted'), 0) == N
        self.wait_for(done, 10.0, 'all measurements applied')
        c = self.counters
        self.assertEqual(c[('imu', 'accepted')], N - 1)
        self.assertEqual(c[('imu', 'rejected_invalid')], 1)
        self.assertEqual(c[('cmd_vel', 'accepted')], 1)
        time.sleep(0.2)
        with self.lock:
            stamps = [o.header.stamp for o in self.odom]
        self.assertEqual(len(stamps), 2 * N - 1, 'one ekf/odom per accepted measurement')
        self.assertEqual(stamps, sorted(stamps))
        last = self.odom[-1]
        self.assertAlmostEqual(last.twist.twist.linear.x, 0.3, places=3)
        self.assertGreater(last.pose.pose.position.x, 0.0)


if __name__ == '__main__':
    rospy.init_node('ekf_node_event_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_event', EventClient, sys.argv)
