# q_target with a learning rate of 0.3 instead of 0.1: fewer visits per cell to learn a value.
extends: q_target.yaml
qlearning: {alpha: 0.3}
