# Three short EKF-DQN(1) episodes with a checkpoint after each: the system tests' run.
extends: ../../config/learner/ekf_dqn_p1.yaml
run:
  name: smoke
  seed: 4
  episodes: 3
  checkpoint_every: 1
  eval_episodes: 2
