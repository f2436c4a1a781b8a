# Default EKF-DQN(1) with Algorithm 1's placement: the gradient steps after each episode
# (100 of them, about one per step of an episode) instead of one per step.
extends: ../ekf_dqn_p1.yaml
dqn: {update_schedule: per_episode, updates_per_episode: 100}
