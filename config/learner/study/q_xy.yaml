# Q-learning's default before the tabular study (docs/results/qlearning_study.md): the
# paper's grid over the physical [x, y, v_L] (paper/qlearning.yaml) on task "default", with
# the same start randomisation, discount and evaluation as dqn.yaml, 1000 episodes.
extends: ../paper/qlearning.yaml
run:
  name: qlearning
  episodes: 1000
  randomize_start: true
  evaluate_after_training: true
  eval_episodes: 20
learning:
  gamma: 0.99
