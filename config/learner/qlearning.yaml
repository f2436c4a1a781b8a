# Tabular Q-learning (Eq. 1), the project's default: the fair tabular baseline chosen by the
# study of docs/results/qlearning_study.md (row q_relative, by the rule fixed before it).
# Its grid is over the egocentric state DQN steers by, in physical units: the next target's
# bearing (sin, cos; 8 bins each) and distance (0-8 m, 8 bins), v_L (5 bins) and which target
# is next (one-hot), instead of the paper's grid over x, y, v_L (paper/qlearning.yaml, kept
# by make reproduce-paper), which plateaus at half the return. Task "default" (0.5 s tick),
# the same start randomisation, discount and evaluation as dqn.yaml. A table learns slowly,
# so it runs as long as it needs to plateau (1000 episodes).
extends: paper/qlearning.yaml
run:
  name: qlearning
  episodes: 1000
  randomize_start: true
  evaluate_after_training: true
  eval_episodes: 20
learning:
  gamma: 0.99
features: {target_one_hot: true, target_relative: true}
qlearning:
  state_features: [target_bearing_sin, target_bearing_cos, target_distance, v, target_0,
                   target_1, target_2]
  bins: [8, 8, 8, 5, 2, 2, 2]
  low: [-1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  high: [1.0, 1.0, 8.0, 0.6, 1.0, 1.0, 1.0]
