#!/usr/bin/env python3
"""The demo (launch/demo.launch) for ~sim_seconds of simulated time from the policy's first
command: every topic of the rviz config (~rviz_config) carries data in that window (a
latched topic, such as the map, may have sent its one message before it)."""
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistStamped

from ekf_dqn_viz.rviz_config import read_display_topics, silent_topics

PKG = 'ekf_dqn_system_tests'
WALL_GUARD = 200.0  # wall s: a failure guard only (the demo runs at 1x real time)
# What the demo promises to show, by rviz display class (at least one display each).
PROMISED = {'rviz/MarkerArray', 'rviz/Marker', 'rviz/Image', 'rviz/Odometry'}


class DemoTopics(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('demo_topics_client')
        cls.displays = read_display_topics(rospy.get_param('~rviz_config'))
        cls.topics = sorted({d.topic for d in cls.displays})
        window = rospy.get_param('~sim_seconds')
        cls.lock = threading.Lock()
        cls.first_command = None
        cls.in_window = {t: 0 for t in cls.topics}
        cls.latched = {t: 0 for t in cls.topics}
        cls.subs = [rospy.Subscriber(t, rospy.AnyMsg, cls.count, callback_args=t)
                    for t in cls.topics]
        cls.subs.append(rospy.Subscriber('nav/cmd_vel', TwistStamped, cls.command))
        deadline = None
        guard = rospy.Rate(20)
        wall_start = time.monotonic()
        cls.reached = False
        while not rospy.is_shutdown() and time.monotonic() - wall_start < WALL_GUARD:
            with cls.lock:
                first = cls.first_command
            if first is not None:
                deadline = first + rospy.Duration(window)
                if rospy.get_rostime() >= deadline:
                    cls.reached = True
                    break
            try:
                guard.sleep()
            except rospy.ROSTimeMovedBackwardsException:
                pass
        cls.window = (cls.first_command, deadline)
        for sub in cls.subs:
            sub.unregister()

    @classmethod
    def count(cls, msg, topic):
        latching = getattr(msg, '_connection_header', {}).get('latching') == '1'
        with cls.lock:
            if latching:
                cls.latched[topic] += 1
            if cls.first_command is not None:
                cls.in_window[topic] += 1

    @classmethod
    def command(cls, msg):
        with cls.lock:
            if cls.first_command is None:
                cls.first_command = msg.header.stamp

    def test_the_config_shows_map_robot_people_camera_ekf_and_safety(self):
        classes = {d.display_class for d in self.displays}
        self.assertTrue(PROMISED <= classes, classes)
        self.assertGreaterEqual(len(self.topics), 6, self.topics)

    def test_the_policy_drove_for_the_whole_window(self):
        self.assertIsNotNone(self.first_command, 'the learner never sent a command')
        self.assertTrue(self.reached, 'sim time never reached %s (window %s)'
                        % (self.window[1], self.window))

    def test_every_rviz_topic_carries_data(self):
        counts = {t: self.in_window[t] + self.latched[t] for t in self.topics}
        self.assertEqual(silent_topics(self.topics, counts), [], counts)

    def test_only_latched_topics_may_be_silent_during_the_window(self):
        quiet = [t for t in silent_topics(self.topics, self.in_window) if not self.latched[t]]
        self.assertEqual(quiet, [], self.in_window)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'demo_topics', DemoTopics)
