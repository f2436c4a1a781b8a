# One change from baseline.yaml (read it first): ssm/turn_away_speed 0.5 rad/s. The baseline's
# timeouts on the study seeds are mostly deadlocks, not slow episodes (scripts/safety_breakdown.py
# and the bags): in 17 of its 30 (28 outside crossing_distracted, which was not read) the
# robot stood longest beside the man by the black target
# (0.54-0.69 m centre to centre, about 0.2 m surface to surface: inside the 0.25 m protective
# separation), 13 of them for 4.7-6.4 s; the greedy policy, whose state does not change while
# the robot stands, asks for the same straight-on command on every tick (seed 101's episode
# 9: the last 60 ticks), which would bring its front corner closer.
# `escape` (escape.yaml) changes nothing there: standing still already leaves the most room.
# With turn_away_speed the node turns the robot in place, whichever way leaves everyone more
# room and brings no one closer, when the command is refused and has no turn of its own that
# is allowed; a new heading is a new state. (Rerun after review: the first version turned
# away from the refusing obstacle's side with the turn's slack, which could creep a corner
# into someone just ahead of the bumper; these results are of the fixed node.)
description: ssm/turn_away_speed 0.5 rad/s (turn in place the way that leaves more room when the command is refused)
runs_root: runs/safety_study_default/turn_away
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/turn_away
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
