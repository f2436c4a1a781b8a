# q_target on the egocentric state DQN steers by: the next target's bearing (sin, cos) and
# distance from the robot, v_L and which target is next, instead of the map position.
extends: q_target.yaml
features: {target_relative: true}
qlearning:
  state_features: [target_bearing_sin, target_bearing_cos, target_distance, v, target_0,
                   target_1, target_2]
  bins: [8, 8, 8, 5, 2, 2, 2]
  low: [-1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  high: [1.0, 1.0, 8.0, 0.6, 1.0, 1.0, 1.0]
