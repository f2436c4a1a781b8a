#!/usr/bin/python3
"""rostest client: in lockstep the simulator never advances without a command
and advances exactly one tick per command; the tick manifest is complete.

No assertion depends on wall-clock speed: positive checks poll with generous timeouts
(failure guards, GUARD s), and "nothing happens" checks only wait a while."""
import collections
import math
import threading
import time
import unittest

import rospy
import rostest
from ekf_dqn_msgs.msg import MissionStatus, People
from ekf_dqn_msgs.srv import ResetEpisode, ResetEpisodeRequest
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, NavSatFix, PointCloud2

TOPICS = {'gps/fix': NavSatFix, 'imu/data': Imu, 'wheel_odom': Odometry,
          'sonar': PointCloud2, 'ground_truth/odom': Odometry,
          'ground_truth/people': People, 'initialpose': PoseWithCovarianceStamped}
GUARD = 30.0  # s; only reached when something is broken


def wait_until(predicate, timeout=GUARD):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.005)
    return predicate()


class LockstepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('lockstep_client')
        cls.lock = threading.Lock()
        cls.statuses = []
        cls.stamps = collections.defaultdict(set)
        cls.clock = []
        cls.truth = {}
        cls.messages = []
        subs = [rospy.Subscriber(name, typ, cls.on_topic, callback_args=name, tcp_nodelay=True)
                for name, typ in TOPICS.items()]
        subs.append(rospy.Subscriber('/clock', Clock, cls.on_clock, tcp_nodelay=True))
        cls.cmd = rospy.Publisher('cmd_vel', TwistStamped, queue_size=10)
        rospy.wait_for_service('sim/reset', timeout=GUARD)
        cls.reset = rospy.ServiceProxy('sim/reset', ResetEpisode)
        # Every link open before the tests' episodes start (instead of a fixed sleep).
        assert wait_until(lambda: all(s.get_num_connections() > 0 for s in subs)), \
            'sensor subscriptions did not connect'
        assert wait_until(lambda: cls.cmd.get_num_connections() > 0), 'cmd_vel did not connect'
        # mission/status last: its first subscriber releases the launch episode's tick 0
        # (wait_for_subscriber), which must be in before a test clears the list.
        rospy.Subscriber('mission/status', MissionStatus, cls.on_status, tcp_nodelay=True)
        assert wait_until(lambda: len(cls.statuses) > 0), 'no tick 0 of the first episode'

    @classmethod
    def on_topic(cls, msg, name):
        with cls.lock:
            cls.stamps[name].add(msg.header.stamp.to_nsec())
            cls.messages.append((name, msg))
            if name == 'ground_truth/odom':
                cls.truth[msg.header.stamp.to_nsec()] = msg.pose.pose.position

    @classmethod
    def on_clock(cls, msg):
        with cls.lock:
            cls.clock.append(msg.clock.to_nsec())

    @classmethod
    def on_status(cls, msg):
        with cls.lock:
            cls.statuses.append(msg)

    def wait_statuses(self, n, timeout=GUARD):
        def have():
            with self.lock:
                return len(self.statuses) >= n
        return wait_until(have, timeout)

    def manifests_complete(self):
        """True once every topic of every received manifest (and /clock) is in."""
        with self.lock:
            return all(s.header.stamp.to_nsec() in self.clock and
                       all(s.header.stamp.to_nsec() in self.stamps[t] for t in s.sensors)
                       for s in self.statuses)

    def send(self, stamp, v=0.25, w=0.0):
        msg = TwistStamped()
        msg.header.stamp = stamp
        msg.twist.linear.x = v
        msg.twist.angular.z = w
        self.cmd.publish(msg)

    def test_lockstep(self):
        with self.lock:
            del self.statuses[:]
        res = self.reset(ResetEpisodeRequest(seed=4))
        self.assertTrue(res.success, res.message)
        self.assertTrue(self.wait_statuses(1), 'no mission/status after sim/reset')
        first = self.statuses[0]
        self.assertEqual(first.tick, 0)
        self.assertEqual(first.header.stamp, res.stamp)
        self.assertIn('initialpose', first.sensors)
        self.assertIn('gps/fix', first.sensors)
        # Nobody subscribes to the camera here, so it is not rendered or listed.
        self.assertFalse([t for t in first.sensors if t.startswith('camera/')])

        # No command: no new tick, however long we wait.
        time.sleep(1.0)
        self.assertEqual(len(self.statuses), 1)

        # A stale stamp does not advance it either.
        self.send(first.header.stamp - rospy.Duration(0.1))
        time.sleep(0.3)
        self.assertEqual(len(self.statuses), 1)

        period_ns = 100000000
        for k in range(1, 31):
            last = self.statuses[-1]
            self.send(last.header.stamp)
            self.assertTrue(self.wait_statuses(k + 1), 'tick %d did not come' % k)
            time.sleep(0.02)
            self.assertEqual(len(self.statuses), k + 1, 'more than one tick per command')
            now = self.statuses[-1]
            self.assertEqual(now.tick, k)
            self.assertEqual(now.header.stamp.to_nsec() - last.header.stamp.to_nsec(), period_ns)

        # Every topic of every manifest arrived with that stamp; /clock too. Topics are
        # separate connections: wait for them, then assert for a message naming the gap.
        wait_until(self.manifests_complete)
        with self.lock:
            for s in self.statuses:
                t = s.header.stamp.to_nsec()
                self.assertIn(t, self.clock)
                for topic in s.sensors:
                    self.assertIn(t, self.stamps[topic], '%s missing at tick %d' % (topic, s.tick))
            self.assertEqual(self.statuses[-1].sensors.count('gps/fix'), 1)  # tick 30: 5 Hz

        # A NaN command is rejected: the tick advances with a zero command.
        last = self.statuses[-1]
        self.send(last.header.stamp, v=float('nan'))
        self.assertTrue(self.wait_statuses(len(self.statuses) + 1))
        self.assertTrue(wait_until(lambda: self.statuses[-1].header.stamp.to_nsec() in self.truth),
                        'no ground truth of the tick after the NaN command')
        with self.lock:
            a = self.truth[last.header.stamp.to_nsec()]
            b = self.truth[self.statuses[-1].header.stamp.to_nsec()]
        self.assertLess(math.hypot(a.x - b.x, a.y - b.y), 1e-9)

        # A reset restarts the tick index with a fresh, later stamp.
        n = len(self.statuses)
        res2 = self.reset(ResetEpisodeRequest(seed=5))
        self.assertTrue(self.wait_statuses(n + 1))
        self.assertEqual(self.statuses[-1].tick, 0)
        self.assertEqual(res2.episode, res.episode + 1)
        self.assertGreater(res2.stamp, self.statuses[-2].header.stamp)

    def drive(self, seed, ticks):
        """One episode of a fixed command sequence; returns what the sim published."""
        with self.lock:
            del self.statuses[:]
            del self.messages[:]
        self.reset(ResetEpisodeRequest(seed=seed, randomize_start=True))
        self.assertTrue(self.wait_statuses(1))
        for k in range(ticks):
            self.send(self.statuses[-1].header.stamp, v=0.2, w=0.3 if k % 20 < 10 else -0.3)
            self.assertTrue(self.wait_statuses(k + 2))
        t0 = self.statuses[0].header.stamp

        # Topics are separate connections: wait until every manifest entry is in.
        def complete():
            with self.lock:
                have = set((n, m.header.stamp.to_nsec()) for n, m in self.messages)
                want = set((t, s.header.stamp.to_nsec()) for s in self.statuses
                           for t in s.sensors)
            return want <= have
        self.assertTrue(wait_until(complete), 'manifest entries missing after %d s' % GUARD)
        with self.lock:
            # Stragglers of the previous episode (stamp < t0) are not part of this one.
            out = [(n, m) for n, m in self.messages if m.header.stamp >= t0]
            out += [('mission/status', s) for s in self.statuses]
        # Stamps differ between episodes (the clock never goes back): compare
        # contents relative to the episode's tick 0.
        rows = []
        for name, m in out:
            m.header.stamp = m.header.stamp - t0
            m.header.seq = 0  # assigned by the transport
            if hasattr(m, 'episode'):
                m.episode = 0
            rows.append((name, m.header.stamp.to_nsec(), str(m)))
        return sorted(rows)

    def test_same_seed_same_output(self):
        a = self.drive(21, 25)
        b = self.drive(21, 25)
        c = self.drive(22, 25)
        self.assertEqual(a, b)
        self.assertNotEqual(a, c)


if __name__ == '__main__':
    rostest.rosrun('ekf_dqn_sim', 'lockstep', LockstepTest)
