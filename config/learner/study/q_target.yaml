# Default Q-learning with the next target in its state: the grid over [x, y, v_L] gains the
# one-hot of which target is next (DQN's target_one_hot), so a cell can tell the legs apart.
extends: q_xy.yaml
features: {target_one_hot: true}
qlearning:
  state_features: [x, y, v, target_0, target_1, target_2]
  bins: [20, 20, 5, 2, 2, 2]
  low: [-1.5, -2.0, 0.0, 0.0, 0.0, 0.0]
  high: [7.5, 6.5, 0.6, 1.0, 1.0, 1.0]
