# Tabular Q-learning (Eq. 1) on a grid over the physical [x (m), y (m), v_L (m/s)].
# The grid covers config/worlds/track.yaml's room (x -1.5..7.5 m, y -2..6.5 m) in
# 0.45 x 0.425 m cells; change low/high with the world.
algorithm: qlearning
run:
  name: qlearning
  seed: 0
  episodes: 150
qlearning:
  alpha: 0.1
  state_features: [x, y, v]
  bins: [20, 20, 5]
  low: [-1.5, -2.0, 0.0]
  high: [7.5, 6.5, 0.6]
