# Default EKF-DQN(1) with two gradient steps per control tick instead of one.
extends: ../ekf_dqn_p1.yaml
dqn: {updates_per_step: 2}
