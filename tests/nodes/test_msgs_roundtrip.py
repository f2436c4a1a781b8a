#!/usr/bin/env python3
"""Round-trips every ekf_dqn_msgs message and service through a separate node."""
import random
import unittest

import genpy
import rospy
import rostest

import ekf_dqn_msgs.msg as msgs
import ekf_dqn_msgs.srv as srvs

PKG = 'ekf_dqn_system_tests'
TIMEOUT = 10.0
# The echo node covers the same list: every message class the package generates.
MESSAGE_TYPES = sorted(n for n in dir(msgs) if not n.startswith('_')
                       and isinstance(getattr(msgs, n), type)
                       and issubclass(getattr(msgs, n), genpy.Message))


def fill(msg, rng):
    """Sets every field of a genpy message, recursively, to a non-default value."""
    for name, slot_type in zip(msg.__slots__, msg._slot_types):
        setattr(msg, name, value_for(slot_type, getattr(msg, name), rng))
    return msg


def value_for(slot_type, current, rng):
    base, is_array, length = split_array(slot_type)
    if is_array:
        count = length if length else 3
        return [value_for(base, None, rng) for _ in range(count)]
    if base in ('bool',):
        return True
    if base in ('string',):
        return 'v%d' % rng.randrange(1000)
    if base.startswith('uint') or base.startswith('int') or base in ('byte', 'char'):
        return rng.randrange(1, 120)
    if base.startswith('float'):
        # Quarter steps are exact in float32, so equality survives serialisation.
        return rng.randrange(-400, 400) / 4.0
    if base == 'time':
        return rospy.Time(rng.randrange(1, 10**6), rng.randrange(10**9))
    if base == 'duration':
        return rospy.Duration(rng.randrange(1, 100), rng.randrange(10**9))
    sub = current if current is not None and not isinstance(current, list) else \
        genpy.message.get_message_class(base)()
    return fill(sub, rng)


def split_array(slot_type):
    """'float64[36]' -> ('float64', True, 36); 'T[]' -> ('T', True, None)."""
    if not slot_type.endswith(']'):
        return slot_type, False, None
    base, _, size = slot_type[:-1].partition('[')
    return base, True, int(size) if size else None


class MessageRoundTrip(unittest.TestCase):

    def setUp(self):
        self.rng = random.Random(7)

    def test_every_message_type_round_trips(self):
        for msg_type in MESSAGE_TYPES:
            cls = getattr(msgs, msg_type)
            sent = fill(cls(), self.rng)
            pub = rospy.Publisher('echo_in/' + msg_type, cls, queue_size=1, latch=True)
            pub.publish(sent)
            received = rospy.wait_for_message('echo_out/' + msg_type, cls, timeout=TIMEOUT)
            self.assertEqual(sent, received, msg_type)

    def test_every_contract_message_is_generated(self):
        for name in ['EpisodeSummary', 'MissionStatus', 'PredictedState', 'SafetyStatus',
                     'StatePrediction']:
            self.assertIn(name, MESSAGE_TYPES)

    def test_filled_messages_differ_from_defaults(self):
        # Guards the test above: a filler that left defaults would compare equal trivially.
        for msg_type in MESSAGE_TYPES:
            cls = getattr(msgs, msg_type)
            self.assertNotEqual(fill(cls(), self.rng), cls(), msg_type)

    def test_reset_episode_service(self):
        rospy.wait_for_service('echo/reset_episode', timeout=TIMEOUT)
        call = rospy.ServiceProxy('echo/reset_episode', srvs.ResetEpisode)
        req = fill(srvs.ResetEpisodeRequest(), self.rng)
        resp = call(req)
        self.assertTrue(resp.success)
        self.assertEqual(resp.episode, req.seed + 1)
        self.assertEqual(resp.stamp, rospy.Time(req.seed, 500))
        self.assertEqual(resp.start_pose, req.start_pose)

    def test_reset_filter_service(self):
        rospy.wait_for_service('echo/reset_filter', timeout=TIMEOUT)
        call = rospy.ServiceProxy('echo/reset_filter', srvs.ResetFilter)
        req = fill(srvs.ResetFilterRequest(), self.rng)
        req.initial_pose.header.frame_id = 'map'
        resp = call(req)
        self.assertTrue(resp.success)
        self.assertEqual(resp.message,
                         'frame map, cov[0] %.3f' % req.initial_pose.pose.covariance[0])

    def test_mission_status_constants(self):
        m = msgs.MissionStatus
        codes = [m.TERM_NONE, m.TERM_SUCCESS, m.TERM_COLLISION, m.TERM_PERSON, m.TERM_TIMEOUT]
        self.assertEqual(len(set(codes)), len(codes))


if __name__ == '__main__':
    rospy.init_node('test_msgs_roundtrip')
    rostest.rosrun(PKG, 'msgs_roundtrip', MessageRoundTrip)
