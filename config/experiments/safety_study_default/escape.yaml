# One change from baseline.yaml (read it first): ssm/escape true. The baseline's timeouts on
# the study seeds are mostly deadlocks, not slow episodes (turn_away.yaml has the count):
# the robot stops within the protective separation of a person who stands still (the man by
# the black target, about 0.2 m away at 45 degrees to its right), the learner's command
# would come closer, and the greedy policy repeats it on every tick until the episode ends. With escape
# the node takes, when every speed of the command is refused, whichever motion leaves the
# most room, which moves the robot out of the state the policy is stuck in.
description: ssm/escape true (the motion that leaves the most room when the command is refused)
runs_root: runs/safety_study_default/escape
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/escape
safety_params: {ssm: {escape: true, turn_away_speed: 0.0}}
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
