# Three short EKF-DQN(1) episodes of the paper configuration (task paper), checkpointed at
# the default interval: the system tests' run.
extends: ../../config/learner/paper/ekf_dqn_p1.yaml
run:
  name: smoke
  seed: 4
  episodes: 3
  eval_episodes: 2
# A greedy validation round (one episode) after episodes 2 and 3: the learner's rostest
# checks validation.csv, selected.pt and that evaluation drives it, through the stack.
validation:
  every: 1
  start: 2
  episodes: 1
