# Do 3-step returns raise the validated sixty-room policy's greedy success on the held-out
# rooms 1-10? One change (dqn.n_step: 3) on multiworld_validation.yaml's validated group,
# the same six seeds, so the test is paired by seed. Run with OPENBLAS_NUM_THREADS=2, as
# that group was, so its runs here are the same runs (shared runs_root):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_n_step.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_n_step.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated,multi_450_egocentric_60_validated_n3'
# Rule, fixed before the runs: issue 16's multi-world goal (greedy >= 80 % on held-out
# worlds) counts as met by a group if its mean over the six seeds is >= 80 % and at least
# five of the six seeds reach 80 %; settled if the lower end of the mean's 95 % t interval
# is >= 80 % too. 3-step returns replace one-step in the multi-world recipe if their mean is
# higher and their count of seeds at >= 80 % no lower.
# A third group, added while the first two trained and before any of their held-out
# evaluations: epsilon x0.99 per episode, the track's schedule stretched to 450 episodes, one
# change on the one-step group, under the same rule (replaces x0.97 for the multi-world
# recipe if its mean is higher and its count of seeds at >= 80 % no lower).
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py ... --compare \
#     'multi_450_egocentric_60_validated,multi_450_egocentric_60_validated_n3;multi_450_egocentric_60_validated,multi_450_egocentric_60_validated_eps099'
# Outcome (docs/results/multiworld_n_step/cross_world.md): 3-step returns fail (63.9 % on
# the held-out rooms against 80.7 %, -16.8 points); epsilon x0.99 passes and meets the goal
# (86.0 +- 5.6 %, five of six seeds >= 80 %, the interval's lower end 80.4 %), so the
# multi-world recipe takes it; report seeds: multiworld_report.yaml.
description: the validated sixty-room policy with one-step and with 3-step returns, and with epsilon x0.99
runs_root: runs/multiworld_validation
results: docs/results/multiworld_n_step
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_n3,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, 3-step returns",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_n3, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + dqn.n_step: 3"}
  - {name: multi_450_egocentric_60_validated,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on rooms 192-201",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60 + validation on rooms 192-201"}
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
