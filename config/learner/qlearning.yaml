# Tabular Q-learning (Eq. 1), the project's default: the paper's state grid over the
# physical [x, y, v_L] (paper/qlearning.yaml) on task "default" (0.5 s tick), with the
# same start randomisation, discount and evaluation as dqn.yaml. A table has no heading
# and no target, so it runs as long as it needs to plateau (1000 episodes).
extends: paper/qlearning.yaml
run:
  name: qlearning
  episodes: 1000
  randomize_start: true
  evaluate_after_training: true
  eval_episodes: 20
learning:
  gamma: 0.99
