#!/usr/bin/env python3
"""The safety node outside lockstep (~lockstep false) in front of a realtime simulator.

Plays a learner that drives straight on at 0.3 m/s, sending nav/cmd_vel at 20 Hz (wall)
stamped 7 ms before its clock's now, so that no command carries a frame's or a scan's
stamp: the node must track what the frames and scans showed at their own times. A person
stands 0.8 m ahead: the robot must slow and stop short of them, never touching them, for
the 6 simulated seconds the client drives (at 0.3 m/s it would reach them in about 2).
"""
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistStamped

from ekf_dqn_msgs.msg import MissionStatus, SafetyStatus
from ekf_dqn_msgs.srv import ResetEpisode

PKG = 'ekf_dqn_system_tests'
SPEED = 0.3
DRIVE_S = 6.0
OFFSET = rospy.Duration(0.007)


class SafetyRealtime(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('safety_realtime_client')
        cls.lock = threading.Lock()
        cls.out, cls.reasons, cls.statuses = [], [], []
        cls.subs = [
            rospy.Subscriber('cmd_vel', TwistStamped, cls.collect, callback_args=cls.out),
            rospy.Subscriber('safety/status', SafetyStatus, cls.collect,
                             callback_args=cls.reasons),
            rospy.Subscriber('mission/status', MissionStatus, cls.collect,
                             callback_args=cls.statuses)]
        nav = rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=10)
        rospy.wait_for_service('sim/reset', timeout=30)
        deadline = time.monotonic() + 30
        while rospy.Time.now() <= rospy.Time(0) + OFFSET and time.monotonic() < deadline:
            time.sleep(0.05)  # the simulator's clock has not reached this client yet
        assert rospy.Time.now() > rospy.Time(0) + OFFSET, 'no /clock from the simulator'
        # The node subscribes before it loads its model and answers only once it spins: a
        # standing command answered on cmd_vel says it is up.
        deadline = time.monotonic() + 30
        while not cls.out and time.monotonic() < deadline and not rospy.is_shutdown():
            probe = TwistStamped()
            probe.header.stamp = rospy.Time.now()
            nav.publish(probe)
            time.sleep(0.1)
        assert cls.out, 'the safety node never answered on cmd_vel'
        reset = rospy.ServiceProxy('sim/reset', ResetEpisode)(seed=1, randomize_start=False)
        cls.start = reset.stamp
        cls.sent = 0
        while (rospy.Time.now() - cls.start).to_sec() < DRIVE_S and not rospy.is_shutdown():
            cmd = TwistStamped()
            cmd.header.stamp = rospy.Time.now() - OFFSET
            cmd.twist.linear.x = SPEED
            nav.publish(cmd)
            cls.sent += 1
            time.sleep(0.05)
        time.sleep(0.3)

    @classmethod
    def collect(cls, msg, into):
        with cls.lock:
            into.append(msg)

    def episode(self):
        return [m for m in self.statuses if m.header.stamp >= self.start]

    def test_the_robot_stops_short_of_the_person(self):
        with self.lock:
            speeds = [m.twist.linear.x for m in self.out if m.header.stamp > self.start]
            reasons = [m.reason for m in self.reasons
                       if m.header.stamp > self.start and m.reason]
            ticks = self.episode()
        self.assertGreater(len(speeds), 0.5 * self.sent, 'the node answered too few commands')
        self.assertTrue(ticks, 'no mission/status from the simulator')
        self.assertFalse(any(t.hit_person for t in ticks), reasons[-5:])
        self.assertTrue(any('person' in r for r in reasons), set(reasons))
        # Stopped by the person's track, not by the fail-safe once they filled the view
        # nearer than the camera can measure.
        self.assertFalse([r for r in reasons if r.startswith('bad frame')], set(reasons))
        # It stopped short: the last second of commands drives on no more.
        self.assertEqual(max(speeds[-20:]), 0.0, speeds[-20:])
        self.assertGreater(ticks[-1].min_person_separation, 0.1, ticks[-1])


if __name__ == '__main__':
    rostest.rosrun(PKG, 'safety_realtime', SafetyRealtime)
