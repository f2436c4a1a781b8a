"""ROS glue of the learner: the lockstep environment client and the learner node.

Everything that knows about rospy lives here; the `ekf_dqn_learning` module it drives
imports no ROS at all.
"""
