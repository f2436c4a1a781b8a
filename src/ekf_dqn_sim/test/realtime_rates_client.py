#!/usr/bin/python3
"""rostest client for realtime mode.

Sensor scheduling is checked in sim time, from header stamps, exactly: over a window of
several sim seconds every tick is present and each topic carries exactly the ticks on
which it is due (episode tick % round(1 / (rate * control_period)) == 0), i.e. its
configured rate. Separately, sim time must advance at real_time_factor against the wall
clock within a generous factor (0.5x-1.5x over >= 4 wall seconds), which a loaded shared
CI machine still meets; a wall-clock message rate would not be a stable measure there.
"""
import collections
import threading
import time
import unittest

import rospy
import rostest
from ekf_dqn_msgs.msg import MissionStatus
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, NavSatFix, PointCloud2

SIM = '/simulator/'
# topic -> (type, rate parameter of the simulator or None for every tick)
TOPICS = {'/clock': (Clock, None), 'gps/fix': (NavSatFix, 'gps/rate'),
          'imu/data': (Imu, 'imu/rate'), 'wheel_odom': (Odometry, 'wheel_odom/rate'),
          'sonar': (PointCloud2, 'sonar/rate'), 'ground_truth/odom': (Odometry, None),
          'mission/status': (MissionStatus, None),
          'camera/rgb/image_raw': (Image, 'camera/rate'),
          'camera/depth/image_raw': (Image, 'camera/rate'),
          'camera/rgb/camera_info': (CameraInfo, 'camera/rate')}
SIM_WINDOW = 4.0   # s of sim time checked exactly
WALL_WINDOW = 4.0  # s of wall time for the real-time factor
RTF_BOUNDS = (0.5, 1.5)


class RatesTest(unittest.TestCase):
    def test_rates(self):
        rospy.init_node('realtime_rates_client')
        period = rospy.get_param(SIM + 'control_period')
        period_ns = int(round(period * 1e9))
        rtf = rospy.get_param(SIM + 'real_time_factor')
        every = {}
        hz = {}
        for name, (_, param) in TOPICS.items():
            rate = rospy.get_param(SIM + param) if param else 1.0 / period
            every[name] = max(1, int(round(1.0 / (rate * period))))
            hz[name] = 1.0 / (every[name] * period)

        lock = threading.Lock()
        stamps = collections.defaultdict(list)  # topic -> header stamps (ns), in arrival order
        ticks = {}                               # status stamp (ns) -> (episode, tick)
        clock = []                               # (wall monotonic s, sim ns) per /clock

        def cb(msg, name):
            now = time.monotonic()
            t = msg.clock.to_nsec() if name == '/clock' else msg.header.stamp.to_nsec()
            with lock:
                stamps[name].append(t)
                if name == '/clock':
                    clock.append((now, t))
                elif name == 'mission/status':
                    ticks[t] = (msg.episode, msg.tick)
        subs = [rospy.Subscriber(name, typ, cb, callback_args=name)
                for name, (typ, _) in TOPICS.items()]

        # Failure guards only (generous): connect, then collect enough of both clocks.
        end = time.monotonic() + 30.0
        while any(s.get_num_connections() == 0 for s in subs) and time.monotonic() < end:
            time.sleep(0.05)
        self.assertTrue(all(s.get_num_connections() > 0 for s in subs),
                        'not connected: %s' % [s.name for s in subs
                                               if s.get_num_connections() == 0])
        end = time.monotonic() + 40.0
        while time.monotonic() < end:
            time.sleep(0.1)
            with lock:
                if len(stamps) < len(TOPICS) or len(clock) < 2:
                    continue
                first = max(v[0] for v in stamps.values())
                last = min(v[-1] for v in stamps.values())
                wall = clock[-1][0] - clock[0][0]
            if last - first >= (SIM_WINDOW + 1.0) * 1e9 and wall >= WALL_WINDOW:
                break
        for s in subs:
            s.unregister()

        with lock:
            self.assertEqual(len(stamps), len(TOPICS), 'silent: %s' % (set(TOPICS) - set(stamps)))
            # From `a` on every topic was connected; up to `b` every topic's messages are in.
            a = max(v[0] for v in stamps.values()) + 2 * period_ns
            b = min(v[-1] for v in stamps.values())
            self.assertGreaterEqual(b - a, SIM_WINDOW * 1e9, 'only %.2f sim s' % ((b - a) / 1e9))
            window = sorted(t for t in ticks if a <= t <= b)
            self.assertEqual(window[0], a)
            # Every tick is there, one control period apart (resets included).
            self.assertEqual([y - x for x, y in zip(window, window[1:])],
                             [period_ns] * (len(window) - 1))
            sim_s = len(window) * period
            for name in TOPICS:
                got = sorted(t for t in stamps[name] if a <= t <= b)
                due = [t for t in window if ticks[t][1] % every[name] == 0]
                self.assertEqual(got, due, '%s: not exactly the due ticks' % name)
                rate = len(got) / sim_s
                # One message of slack for the phase of the window.
                self.assertAlmostEqual(rate, hz[name], delta=1.0 / sim_s + 1e-9,
                                       msg='%s at %.2f Hz of sim time, expected %.2f'
                                       % (name, rate, hz[name]))
            (w0, s0), (w1, s1) = clock[0], clock[-1]
        measured = (s1 - s0) / 1e9 / (w1 - w0)
        self.assertGreaterEqual(w1 - w0, WALL_WINDOW - 0.5)
        lo, hi = RTF_BOUNDS
        self.assertTrue(lo * rtf <= measured <= hi * rtf,
                        'sim time advanced %.2fx wall time, expected %.1f x [%.1f, %.1f]'
                        % (measured, rtf, lo, hi))


if __name__ == '__main__':
    rostest.rosrun('ekf_dqn_sim', 'realtime_rates', RatesTest)
