# Two EKF-DQN(1) episodes of the default configuration through the full stack with the
# safety node (tests/safety_stack.test).
extends: ../../config/learner/ekf_dqn_p1.yaml
run:
  name: safety_stack
  seed: 2
  episodes: 2
  checkpoint_every: 1
  eval_episodes: 0
