#!/usr/bin/python3
"""rostest client: plays a synthetic lockstep run into ekf_node and checks its outputs.

Acts as simulator and learner at once: for each tick it publishes the sensors, the
manifest and the command of the previous tick in a shuffled order across topics, then
waits for the EKF's tick. Two episodes carry the same data shifted in time, so a
deterministic, order-independent EKF must produce identical values in both. One
wheel_odom of the second episode has an all-zero quaternion: its twist is still used
(the estimates stay identical), its pose dropped and counted, that tick has no map -> odom.
"""
import math
import random
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from ekf_dqn_msgs.msg import MissionStatus, StatePrediction
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped, TwistStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, NavSatFix, NavSatStatus
from tf2_msgs.msg import TFMessage

PERIOD_NS = 100000000
EPISODE_TICKS = 25
NAN_GPS_TICK = 10
OUTLIER_GPS_TICK = 14          # a 20 m jump: gated out, counted
HELD_BACK_TICKS = (3, 16)   # ticks where one input is held back to prove the node waits
BAD_POSE_TICK = 20          # episode 1: wheel_odom with an invalid (all-zero) quaternion
V, W = 0.3, 0.2              # commanded twist after tick 0
WGS84_A = 6378137.0
WGS84_E2 = 6.69437999014e-3


def enu_to_geodetic(datum, east, north):
    """Small-offset inverse of the ENU projection (mm-accurate over tens of metres)."""
    lat0 = math.radians(datum[0])
    s = math.sin(lat0)
    n_radius = WGS84_A / math.sqrt(1 - WGS84_E2 * s * s)
    m_radius = n_radius * (1 - WGS84_E2) / (1 - WGS84_E2 * s * s)
    return (datum[0] + math.degrees(north / m_radius),
            datum[1] + math.degrees(east / (n_radius * math.cos(lat0))), datum[2])


def stamp_of(ns):
    return rospy.Time(ns // 1000000000, ns % 1000000000)


class Truth(object):
    """Unicycle ground truth of one episode, integrated per tick."""

    def __init__(self):
        self.x, self.y, self.yaw = 1.0, -2.0, 0.5

    def step(self, v, w, dt):
        self.x += v * dt * math.cos(self.yaw + 0.5 * w * dt)
        self.y += v * dt * math.sin(self.yaw + 0.5 * w * dt)
        self.yaw += w * dt


def mount(frame, height):
    t = TransformStamped()
    t.header.frame_id, t.child_frame_id = 'base_link', frame
    t.transform.translation.z = height
    t.transform.rotation.w = 1.0
    return t


class LockstepClient(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.odom = []
        self.pred = []
        self.diag = None
        self.tf = []
        self.odom_in = {}
        datum = '/ekf_node/datum/'
        self.datum = (rospy.get_param(datum + 'latitude'), rospy.get_param(datum + 'longitude'),
                      rospy.get_param(datum + 'altitude'))
        self.horizon = rospy.get_param('/ekf_node/prediction/horizon')
        self.pubs = {
            'clock': rospy.Publisher('/clock', Clock, queue_size=10),
            'gps': rospy.Publisher('gps/fix', NavSatFix, queue_size=100),
            'imu': rospy.Publisher('imu/data', Imu, queue_size=100),
            'odom': rospy.Publisher('wheel_odom', Odometry, queue_size=100),
            'cmd': rospy.Publisher('cmd_vel', TwistStamped, queue_size=100),
            'status': rospy.Publisher('mission/status', MissionStatus, queue_size=100),
            'init': rospy.Publisher('initialpose', PoseWithCovarianceStamped, queue_size=100),
        }
        rospy.Subscriber('ekf/odom', Odometry, self.on_odom, queue_size=1000)
        rospy.Subscriber('ekf/prediction', StatePrediction, self.on_pred, queue_size=1000)
        rospy.Subscriber('diagnostics', DiagnosticArray, self.on_diag, queue_size=10)
        rospy.Subscriber('/tf', TFMessage, self.on_tf, queue_size=1000)
        # The simulator's sensor frames (in lockstep ekf_node waits for them).
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform([mount('gps_link', 0.5), mount('imu_link', 0.15)])
        self.wait_for(lambda: all(p.get_num_connections() > 0 for k, p in self.pubs.items()
                                  if k != 'clock'), 20.0, 'ekf_node subscriptions')
        time.sleep(0.5)  # let ekf_node's publishers connect to our subscribers

    def on_odom(self, msg):
        with self.lock:
            self.odom.append(msg)

    def on_pred(self, msg):
        with self.lock:
            self.pred.append(msg)

    def on_tf(self, msg):
        with self.lock:
            self.tf += [t for t in msg.transforms if t.header.frame_id == 'map']

    def on_diag(self, msg):
        with self.lock:
            self.diag = msg

    def wait_for(self, condition, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.005)
        self.fail('timed out waiting for ' + what)

    # ------------------------------------------------------------ message makers

    def gps(self, t, truth, k):
        m = NavSatFix()
        m.header.stamp, m.header.frame_id = t, 'gps_link'
        m.status.status = NavSatStatus.STATUS_FIX
        jump = 20.0 if k == OUTLIER_GPS_TICK else 0.0
        m.latitude, m.longitude, m.altitude = enu_to_geodetic(
            self.datum, truth.x + jump + 0.05 * math.sin(k), truth.y + 0.05 * math.cos(k))
        if k == NAN_GPS_TICK:
            m.latitude = float('nan')
        m.position_covariance = [0.0625, 0, 0, 0, 0.0625, 0, 0, 0, 0.25]
        m.position_covariance_type = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
        return m

    def imu(self, t, w):
        m = Imu()
        m.header.stamp, m.header.frame_id = t, 'imu_link'
        m.orientation.w = 1.0
        m.orientation_covariance[0] = -1.0
        m.angular_velocity.z = w
        m.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        return m

    def wheel_odom(self, t, v, w, truth):
        m = Odometry()
        m.header.stamp, m.header.frame_id, m.child_frame_id = t, 'odom', 'base_link'
        m.pose.pose.position.x, m.pose.pose.position.y = truth.x - 1.0, truth.y + 2.0
        m.pose.pose.orientation.z = math.sin(0.5 * (truth.yaw - 0.5))
        m.pose.pose.orientation.w = math.cos(0.5 * (truth.yaw - 0.5))
        m.twist.twist.linear.x, m.twist.twist.angular.z = v, w
        m.twist.covariance[0] = m.twist.covariance[35] = 4e-4
        self.odom_in[t] = m.pose.pose
        return m

    def initial_pose(self, t):
        m = PoseWithCovarianceStamped()
        m.header.stamp, m.header.frame_id = t, 'map'
        m.pose.pose.position.x, m.pose.pose.position.y = 1.0, -2.0
        m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(0.25), math.cos(0.25)
        m.pose.covariance[0] = m.pose.covariance[7] = 0.01
        m.pose.covariance[35] = 0.0025
        return m

    # ------------------------------------------------------------ the run

    def play_episode(self, episode, t0_ns, rng, bad_pose_tick=None):
        truth = Truth()
        for k in range(EPISODE_TICKS):
            t = stamp_of(t0_ns + k * PERIOD_NS)
            v, w = (0.0, 0.0) if k == 0 else (V, W)
            if k > 0:
                truth.step(v, w, 0.1)
            self.pubs['clock'].publish(Clock(clock=t))
            odom = self.wheel_odom(t, v, w, truth)
            if k == bad_pose_tick:
                odom.pose.pose.orientation.z = odom.pose.pose.orientation.w = 0.0
                del self.odom_in[t]
            msgs = [('imu', self.imu(t, w)), ('odom', odom)]
            names = ['imu/data', 'wheel_odom']
            if k % 2 == 0:
                msgs.append(('gps', self.gps(t, truth, k)))
                names.append('gps/fix')
            if k == 0:
                msgs.append(('init', self.initial_pose(t)))
                names.append('initialpose')
            status = MissionStatus()
            status.header.stamp, status.header.frame_id = t, 'map'
            status.episode, status.tick, status.sensors = episode, k, names + ['sonar']
            msgs.append(('status', status))
            if k > 0:  # the learner's answer to the previous tick
                cmd = TwistStamped()
                cmd.header.stamp = stamp_of(t0_ns + (k - 1) * PERIOD_NS)
                cmd.twist.linear.x, cmd.twist.angular.z = V, W
                msgs.append(('cmd', cmd))
            rng.shuffle(msgs)
            held = msgs.pop() if k in HELD_BACK_TICKS else None
            for name, msg in msgs:
                self.pubs[name].publish(msg)
            if held is not None:
                time.sleep(0.3)
                with self.lock:
                    early = [o for o in self.odom if o.header.stamp == t]
                self.assertEqual(early, [], 'tick %d published before %s arrived'
                                 % (k, held[0]))
                self.pubs[held[0]].publish(held[1])
            self.wait_for(lambda: any(o.header.stamp == t for o in self.odom) and
                          any(p.header.stamp == t for p in self.pred), 10.0,
                          'ekf output of episode %d tick %d' % (episode, k))
        return truth

    def values(self, msgs):
        return [(o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.orientation.z,
                 o.pose.pose.orientation.w, o.twist.twist.linear.x, o.twist.twist.angular.z,
                 tuple(o.pose.covariance)) for o in msgs]

    def check_map_to_odom(self, odom):
        """map -> odom, one per tick, composes with wheel_odom's pose into the EKF pose."""
        with self.lock:
            tf = list(self.tf)
        odom = [o for o in odom if o.header.stamp in self.odom_in]  # none for a bad pose
        self.assertEqual([t.header.stamp for t in tf], [o.header.stamp for o in odom])
        for t, o in zip(tf, odom):
            self.assertEqual(t.child_frame_id, 'odom')
            q = t.transform.rotation
            a = 2.0 * math.atan2(q.z, q.w)
            p = self.odom_in[t.header.stamp]
            b = 2.0 * math.atan2(p.orientation.z, p.orientation.w)
            x = t.transform.translation.x + math.cos(a) * p.position.x - math.sin(a) * p.position.y
            y = t.transform.translation.y + math.sin(a) * p.position.x + math.cos(a) * p.position.y
            e = o.pose.pose
            yaw = 2.0 * math.atan2(e.orientation.z, e.orientation.w)
            self.assertAlmostEqual(x, e.position.x, places=9)
            self.assertAlmostEqual(y, e.position.y, places=9)
            self.assertAlmostEqual(math.remainder(a + b - yaw, 2 * math.pi), 0.0, places=9)

    def test_lockstep_sequence(self):
        t0 = 0  # the simulator starts at t = 0
        t1 = t0 + 2 * EPISODE_TICKS * PERIOD_NS  # sim time never goes back across resets
        truth = self.play_episode(0, t0, random.Random(1))
        self.play_episode(1, t1, random.Random(2), BAD_POSE_TICK)
        time.sleep(0.5)  # anything extra the node would publish arrives meanwhile

        with self.lock:
            odom, pred = list(self.odom), list(self.pred)
        n = 2 * EPISODE_TICKS
        self.assertEqual(len(odom), n, 'exactly one ekf/odom per tick')
        self.assertEqual(len(pred), n, 'exactly one ekf/prediction per tick')
        expected = [stamp_of(t0 + k * PERIOD_NS) for k in range(EPISODE_TICKS)] + \
                   [stamp_of(t1 + k * PERIOD_NS) for k in range(EPISODE_TICKS)]
        self.assertEqual([o.header.stamp for o in odom], expected)
        self.assertEqual([p.header.stamp for p in pred], expected)
        for o in odom:
            self.assertEqual((o.header.frame_id, o.child_frame_id), ('map', 'base_link'))
            self.assertTrue(all(math.isfinite(c) for c in o.pose.covariance))
        for p in pred:
            self.assertEqual([s.horizon for s in p.states], list(range(1, self.horizon + 1)))
            for s in p.states:
                self.assertEqual(s.stamp, p.header.stamp + rospy.Duration(
                    0, s.horizon * PERIOD_NS))
        # Same inputs, other arrival orders, other time: identical estimates.
        self.assertEqual(self.values(odom[:EPISODE_TICKS]), self.values(odom[EPISODE_TICKS:]))
        last = odom[EPISODE_TICKS - 1].pose.pose.position
        self.assertLess(math.hypot(last.x - truth.x, last.y - truth.y), 0.3)
        self.check_map_to_odom(odom)
        self.assertEqual(len(self.tf), n - 1)
        # The prediction holds the command of the previous tick (zero at tick 0).
        self.assertEqual(pred[0].command.linear.x, 0.0)
        self.assertAlmostEqual(pred[1].command.linear.x, V)

        def counters():
            if self.diag is None:
                return None
            return {(s.name, kv.key): int(kv.value) for s in self.diag.status for kv in s.values}
        self.wait_for(lambda: counters() and counters()[('ekf_node: filter', 'published')] == n,
                      5.0, 'diagnostics after the run')
        c = counters()
        self.assertEqual(c[('ekf_node: gps', 'rejected_invalid')], 2)
        self.assertEqual(c[('ekf_node: gps', 'rejected_outlier')], 2)
        self.assertEqual(c[('ekf_node: gps', 'accepted')], 2 * (EPISODE_TICKS // 2 + 1) - 4)
        self.assertEqual(c[('ekf_node: imu', 'accepted')], n)
        self.assertEqual(c[('ekf_node: wheel_odom', 'accepted')], n)  # twist of the bad pose too
        self.assertEqual(c[('ekf_node: wheel_odom', 'rejected_invalid')], 1)
        self.assertEqual(c[('ekf_node: filter', 'callback_errors')], 0)
        self.assertEqual(c[('ekf_node: initialpose', 'accepted')], 2)
        self.assertEqual(c[('ekf_node: filter', 'resets')], 2)


if __name__ == '__main__':
    rospy.init_node('ekf_node_lockstep_client')
    rostest.rosrun('ekf_dqn_estimation', 'ekf_node_lockstep', LockstepClient, sys.argv)
