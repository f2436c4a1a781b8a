#!/usr/bin/python3
"""rostest client: event-mode robustness of ekf_node on sim time.

The client owns /clock and publishes wheel odometry along it. Then: a GPS fix stamped
1,000 s ahead of the clock is rejected (rejected_future) without moving the filter time; a
cmd_vel of 1e6 m/s is rejected (rejected_invalid) and does not move the estimate; an IMU
in a frame tf does not know is dropped (rejected_no_tf), and used once the frame is
published; the clock jumping back (a bag loop) resets the filter (clock_jumps), which then
follows the new timeline. Every wait is on the node's counters or outputs.
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped, TwistStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, NavSatFix, NavSatStatus

STEP = 0.1  # s of sim time between odometry messages
SPEED = 0.3  # m/s


def ros_time(seconds):
    return rospy.Time.from_sec(round(seconds, 6))


class TimeClient(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.odom = []
        self.counters = {}
        self.pubs = {'clock': rospy.Publisher('/clock', Clock, queue_size=10),
                     'odom': rospy.Publisher('wheel_odom', Odometry, queue_size=100),
                     'gps': rospy.Publisher('gps/fix', NavSatFix, queue_size=10),
                     'imu': rospy.Publisher('imu/data', Imu, queue_size=10),
                     'cmd': rospy.Publisher('cmd_vel', TwistStamped, queue_size=10)}
        self.odom_sub = rospy.Subscriber('ekf/odom', Odometry, self.on_odom, queue_size=1000)
        rospy.Subscriber('diagnostics', DiagnosticArray, self.on_diag, queue_size=100)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.datum = [rospy.get_param('/ekf_node/datum/' + k)
                      for k in ('latitude', 'longitude', 'altitude')]
        self.publish_clock(100.0)
        self.wait_for(lambda: all(p.get_num_connections() > 0 for k, p in self.pubs.items()
                                  if k != 'clock') and self.counters and
                      self.odom_sub.get_num_connections() > 0, 30.0, 'ekf_node connections')

    def on_odom(self, msg):
        with self.lock:
            self.odom.append(msg)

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

    def publish_clock(self, seconds):
        self.pubs['clock'].publish(Clock(clock=ros_time(seconds)))

    def drive(self, t0, steps):
        """Odometry every STEP from t0, the clock along; paced on the node's counters."""
        for k in range(steps):
            t = t0 + k * STEP
            self.publish_clock(t)
            m = Odometry()
            m.header.stamp = ros_time(t)
            m.header.frame_id, m.child_frame_id = 'odom', 'base_link'
            m.pose.pose.orientation.w = 1.0
            m.twist.twist.linear.x = SPEED
            m.twist.covariance[0] = m.twist.covariance[35] = 1e-4
            before = self.count('wheel_odom', 'received')
            self.pubs['odom'].publish(m)
            self.wait_for(lambda: self.count('wheel_odom', 'received') > before, 10.0,
                          'odometry at %.1f s received' % t)

    def latest(self):
        with self.lock:
            return max(self.odom, key=lambda o: o.header.stamp) if self.odom else None

    def test_time_limits_and_frames(self):
        self.drive(100.0, 10)
        self.wait_for(lambda: self.latest() and self.latest().header.stamp >= ros_time(100.8),
                      10.0, 'estimates along the clock')

        # A fix 1,000 s ahead: rejected, the filter time does not jump there.
        fix = NavSatFix()
        fix.header.stamp, fix.header.frame_id = ros_time(2000.0), ''
        fix.status.status = NavSatStatus.STATUS_FIX
        fix.latitude, fix.longitude, fix.altitude = self.datum
        fix.position_covariance_type = NavSatFix.COVARIANCE_TYPE_UNKNOWN
        self.pubs['gps'].publish(fix)
        self.wait_for(lambda: self.count('gps', 'rejected_future') == 1, 10.0, 'future fix')
        # A command far beyond the robot's limits: rejected like a NaN.
        cmd = TwistStamped()
        cmd.header.stamp = ros_time(101.0)
        cmd.twist.linear.x = 1e6
        self.pubs['cmd'].publish(cmd)
        self.wait_for(lambda: self.count('cmd_vel', 'rejected_invalid') == 1, 10.0, 'bad command')
        self.drive(101.0, 10)
        self.wait_for(lambda: self.latest().header.stamp >= ros_time(101.8), 10.0,
                      'estimates after the future fix')
        last = self.latest()
        self.assertLess(last.header.stamp, ros_time(103.0))
        self.assertLess(last.pose.pose.position.x, 1.0)  # 2 s at 0.3 m/s, no 1e6 m/s step
        self.assertEqual(self.count('wheel_odom', 'rejected_stale'), 0)
        self.assertEqual(self.count('cmd_vel', 'accepted'), 0)

        # An IMU in a frame tf does not know: dropped, never used unrotated.
        imu = Imu()
        imu.header.frame_id = 'imu_sideways'
        imu.orientation.w = 1.0
        imu.orientation_covariance[0] = -1.0
        imu.angular_velocity.x = 0.0  # sideways: the base's yaw rate would be on x
        imu.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        imu.header.stamp = ros_time(102.0)
        self.pubs['imu'].publish(imu)
        self.wait_for(lambda: self.count('imu', 'rejected_no_tf') == 1, 10.0, 'missing frame')
        mount = TransformStamped()
        mount.header.frame_id, mount.child_frame_id = 'base_link', 'imu_sideways'
        mount.transform.rotation.y = mount.transform.rotation.w = math.sqrt(0.5)  # pitch pi/2
        self.static_tf.sendTransform(mount)
        imu.header.stamp = ros_time(102.05)
        self.wait_for(lambda: self.count('imu', 'accepted') >= 1 or
                      (self.pubs['imu'].publish(imu) or time.sleep(0.1)), 20.0,
                      'IMU accepted once its frame is known')
        self.assertEqual(self.count('imu', 'rejected_outlier'), 0)

        # The clock jumps back (bag loop): the filter resets and follows the new timeline.
        resets = self.count('filter', 'resets')
        t = 50.0
        while self.count('filter', 'clock_jumps') == 0 and t < 60.0:
            self.drive(t, 1)
            t += STEP
        self.assertEqual(self.count('filter', 'clock_jumps'), 1)
        self.assertGreater(self.count('filter', 'resets'), resets)
        self.drive(t, 10)
        self.wait_for(lambda: any(ros_time(50.0) <= o.header.stamp < ros_time(61.0)
                                  for o in self.odom), 10.0, 'estimates after the jump')
        self.assertEqual(self.count('filter', 'callback_errors'), 0)


if __name__ == '__main__':
    rospy.init_node('ekf_node_time_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_time', TimeClient, sys.argv)
