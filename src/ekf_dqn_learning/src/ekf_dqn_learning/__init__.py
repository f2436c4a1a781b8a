"""ROS-free core of the EKF-DQN learner.

Agents (DQN, EKF-DQN(p), tabular Q-learning), replay memory, state features, the
paper's reward (Eq. 10), the training loop over an abstract environment, run folders,
metrics, statistics and plots. Nothing in this package imports rospy; the ROS node
fills :class:`ekf_dqn_learning.observation.Observation` and implements
:class:`ekf_dqn_learning.env.MissionEnv`.
"""

__version__ = '0.1.0'
