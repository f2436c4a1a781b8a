#!/usr/bin/env python3
"""The safety node between a stand-in learner and the lockstep simulator.

Plays the learner: for every tick k it waits for mission/status (the manifest) and sends
nav/cmd_vel stamped t_k, driving forward; the safety node answers on cmd_vel with the same
stamp. ~expect says what the world holds:
  brake        a person 0.8 m ahead, with person_approach_speed 0.5 (any person may step
               toward the robot): stopped within one tick, never touching them;
  approach     the same person with the default (each track's own velocity): the robot
               slows, stops short of them and turns in place away from them (the stand-in
               learner keeps asking for the same command), never touching them;
  pass         a person 4 m ahead walking away: every command goes through unchanged, every
               frame through the backend ~locator names (a prefix of safety/status's);
  camera_stop  a person 4 m ahead, but the frames reach the safety node through this client,
               which relays ~relay_ticks ticks, then ~blank_ticks ticks with the depth image
               blanked (no valid pixel, as when a wall nearer than the camera's minimum
               range fills it), then none: with the node's blank_depth "sonar" the blank
               ticks turn the robot in place, with "brake" they stop it; the ticks with no
               frame stop it;
  side         a walker coming from the left outside the camera's view: the sonar's track of
               them slows the robot before the camera sees anyone.
"""
import array
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistStamped
from sensor_msgs.msg import Image

from ekf_dqn_msgs.msg import MissionStatus, SafetyStatus
from ekf_dqn_msgs.srv import ResetEpisode

PKG = 'ekf_dqn_system_tests'
TICKS = 10
SPEED = 0.3


class Stamped:
    """Messages by stamp, with a wait for one stamp."""

    def __init__(self):
        self.by_stamp = {}
        self.cond = threading.Condition()

    def add(self, msg):
        with self.cond:
            self.by_stamp[msg.header.stamp.to_nsec()] = msg
            self.cond.notify_all()

    def wait(self, pred, timeout):
        deadline = time.monotonic() + timeout
        with self.cond:
            while True:
                hit = pred(self.by_stamp)
                if hit is not None or time.monotonic() > deadline or rospy.is_shutdown():
                    return hit
                self.cond.wait(0.05)


class SafetyGate(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('safety_gate_client')
        cls.expect = rospy.get_param('~expect')
        cls.relay_ticks = rospy.get_param('~relay_ticks', 3)
        cls.blank_ticks = rospy.get_param('~blank_ticks', 0)
        cls.locator = rospy.get_param('~locator', 'near:')  # safety/status's locator prefix
        cls.status, cls.cmd, cls.safety = Stamped(), Stamped(), Stamped()
        # Frames stamped from here on are not relayed (set once the episode's tick 0 is known;
        # until then everything is, including the tick the simulator sends before any reset,
        # which nobody answers).
        cls.cutoff = None
        cls.period_ns = int(round(rospy.get_param('/simulator/control_period') * 1e9))
        cls.subs = [rospy.Subscriber('mission/status', MissionStatus, cls.status.add),
                    rospy.Subscriber('cmd_vel', TwistStamped, cls.cmd.add),
                    rospy.Subscriber('safety/status', SafetyStatus, cls.safety.add)]
        if cls.expect == 'camera_stop':
            cls.relay_pubs = {t: rospy.Publisher('relay/' + t, Image, queue_size=10)
                              for t in ('camera/rgb/image_raw', 'camera/depth/image_raw')}
            cls.subs += [rospy.Subscriber(t, Image, cls.relay, callback_args=t)
                         for t in cls.relay_pubs]
        cls.nav = rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=10)
        rospy.wait_for_service('sim/reset', timeout=30)
        deadline = time.monotonic() + 30
        # A relayed frame published before the safety node's link is up would be lost.
        pubs = [cls.nav] + list(getattr(cls, 'relay_pubs', {}).values())
        while any(p.get_num_connections() < 1 for p in pubs) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)  # every subscriber's link is up before the episode starts
        cls.stamps, cls.sent = cls.drive()

    @classmethod
    def relay(cls, msg, topic):
        stamp = msg.header.stamp.to_nsec()
        if cls.cutoff is None or stamp < cls.cutoff:
            cls.relay_pubs[topic].publish(msg)
        elif stamp < cls.cutoff + cls.blank_ticks * cls.period_ns:
            if 'depth' in topic:
                msg.data = array.array('f', [math.nan] * (msg.width * msg.height)).tobytes()
                msg.step = 4 * msg.width
            cls.relay_pubs[topic].publish(msg)

    @classmethod
    def drive(cls):
        resp = rospy.ServiceProxy('sim/reset', ResetEpisode)(seed=1, randomize_start=False)
        # Commands wait for their frame, so no frame past the cut-off exists yet.
        cls.cutoff = resp.stamp.to_nsec() + cls.relay_ticks * cls.period_ns
        stamps, sent = [], []
        after = resp.stamp.to_nsec() - 1
        for _ in range(TICKS):
            stamp = cls.status.wait(lambda m: min((s for s in m if s > after), default=None), 10)
            if stamp is None:
                break
            cmd = TwistStamped()
            cmd.header.stamp = rospy.Time(stamp // 10**9, stamp % 10**9)
            cmd.twist.linear.x = SPEED
            cls.nav.publish(cmd)
            if cls.cmd.wait(lambda m: m.get(stamp), 10) is None or \
                    cls.safety.wait(lambda m: m.get(stamp), 10) is None:
                break
            stamps.append(stamp)
            sent.append(cmd)
            after = stamp
        return stamps, sent

    def gated(self):
        return [self.cmd.by_stamp[s].twist.linear.x for s in self.stamps]

    def test_every_command_is_answered_with_its_stamp(self):
        last = self.status.by_stamp[self.stamps[-1]] if self.stamps else None
        self.assertEqual(len(self.stamps), TICKS, 'the stack stalled after %d ticks (%s)'
                         % (len(self.stamps), last and last.termination_reason) + ' %s %s' % (
                             self.gated(), [self.safety.by_stamp[s].reason for s in self.stamps]))
        for s in self.stamps:
            self.assertIn(s, self.safety.by_stamp)

    def test_gating(self):
        speeds = self.gated()
        reasons = [self.safety.by_stamp[s].reason for s in self.stamps]
        if self.expect == 'brake':
            self.assertEqual(speeds[1:], [0.0] * (TICKS - 1), reasons)
            self.assertIn('person', reasons[1])
            self.assertGreater(self.safety.by_stamp[self.stamps[0]].p_person_near, 0.5)
            self.assertFalse(any(self.status.by_stamp[s].hit_person for s in self.stamps))
        elif self.expect == 'approach':
            self.assertTrue(any(0.0 < v < SPEED for v in speeds), (speeds, reasons))
            self.assertIn(0.0, speeds, reasons)
            turning = [s for s, r in zip(self.stamps, reasons)
                       if r.startswith('turning away from person')]
            self.assertTrue(turning, (speeds, reasons))
            # In place, at config/safety/safety_node.yaml's turn_away_speed, either way.
            for s in turning:
                twist = self.cmd.by_stamp[s].twist
                self.assertEqual(twist.linear.x, 0.0)
                self.assertAlmostEqual(abs(twist.angular.z), 0.5, places=6)
            last = self.status.by_stamp[self.stamps[-1]]
            self.assertFalse(any(self.status.by_stamp[s].hit_person for s in self.stamps))
            # Ground truth (metrics only): it stopped short of them, by about the distance
            # it keeps (0.25 m less the locator's error).
            self.assertGreater(last.min_person_separation, 0.1, (speeds, reasons))
        elif self.expect == 'side':
            slowed = [i for i, v in enumerate(speeds) if v < SPEED]
            self.assertTrue(slowed, reasons)
            first = self.safety.by_stamp[self.stamps[slowed[0]]]
            self.assertIn('sonar return', first.limiting, reasons)
            self.assertLess(first.p_person_near, 0.5)
            self.assertEqual(first.nearest_kind, 'unknown')
            self.assertGreater(first.nearest_bearing, 0.5)  # on the left, outside the view
        elif self.expect == 'pass':
            self.assertEqual(speeds, [SPEED] * TICKS, reasons)
            self.assertLess(self.safety.by_stamp[self.stamps[0]].p_person_near, 0.5)
            last = self.safety.by_stamp[self.stamps[-1]]
            # Every tick's frame went through the backend asked for, not around it.
            self.assertTrue(last.locator.startswith(self.locator), last.locator)
            self.assertGreaterEqual(last.frames_classified, TICKS)
        else:
            n, b = self.relay_ticks, self.blank_ticks
            self.assertEqual(speeds[:n], [SPEED] * n, reasons)
            self.assertEqual(speeds[n:], [0.0] * (TICKS - n), reasons)
            turns = [self.cmd.by_stamp[s].twist.angular.z for s in self.stamps[n:n + b]]
            if rospy.get_param('/safety/blank_depth') == 'sonar':
                # Nothing tracked around: the node's own turn, at turn_away_speed.
                self.assertEqual(reasons[n:n + b],
                                 ['turning away from the blank view ahead'] * b)
                self.assertEqual([abs(w) for w in turns], [0.5] * b)
            else:
                # A bad frame each, until the last good one is camera_timeout old.
                self.assertEqual(reasons[n], 'bad frame: no valid depth pixel')
                for r in reasons[n:n + b]:
                    self.assertTrue(r == reasons[n] or r.startswith('no frame for'), reasons)
                self.assertEqual(turns, [0.0] * b)
            self.assertEqual(reasons[n + b], 'frame of this tick missing')


if __name__ == '__main__':
    rostest.rosrun(PKG, 'safety_gate', SafetyGate)
