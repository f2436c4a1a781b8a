#!/usr/bin/env python3
"""Echoes every ekf_dqn_msgs message and answers every service, for the round-trip test.

Each message type T arriving on echo_in/T is deserialised and published again on
echo_out/T, so the test sees the generated Python classes and the transport end to end.
"""
import genpy
import rospy

import ekf_dqn_msgs.msg as msgs
import ekf_dqn_msgs.srv as srvs


def message_types():
    """Every message class of ekf_dqn_msgs, so a new message is covered without edits."""
    return sorted(n for n in dir(msgs) if not n.startswith('_')
                  and isinstance(getattr(msgs, n), type)
                  and issubclass(getattr(msgs, n), genpy.Message))


def relay(msg_type):
    pub = rospy.Publisher('echo_out/' + msg_type, getattr(msgs, msg_type), queue_size=10,
                          latch=True)
    return rospy.Subscriber('echo_in/' + msg_type, getattr(msgs, msg_type), pub.publish,
                            queue_size=10)


def answer_reset_episode(req):
    # Derived values, not copies, so the test can tell the reply was built from the request.
    return srvs.ResetEpisodeResponse(success=True, message='seed %d' % req.seed,
                                     episode=req.seed + 1,
                                     stamp=rospy.Time(req.seed, 500),
                                     start_pose=req.start_pose)


def answer_reset_filter(req):
    cov = req.initial_pose.pose.covariance
    return srvs.ResetFilterResponse(success=req.use_initial_pose,
                                    message='frame %s, cov[0] %.3f'
                                    % (req.initial_pose.header.frame_id, cov[0]))


def main():
    rospy.init_node('msg_echo')
    keep = [relay(t) for t in message_types()]
    keep.append(rospy.Service('echo/reset_episode', srvs.ResetEpisode, answer_reset_episode))
    keep.append(rospy.Service('echo/reset_filter', srvs.ResetFilter, answer_reset_filter))
    rospy.spin()


if __name__ == '__main__':
    main()
