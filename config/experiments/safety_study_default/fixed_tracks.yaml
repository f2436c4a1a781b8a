# turn_away_near_small.yaml (today's defaults; read baseline.yaml and turn_away.yaml first)
# again, with the node of commit 5f1f56d: a review found that a sonar return in the camera's
# view could pull a person's track onto the wall behind them (inside the 0.6 m gate, its
# 0.05 m error outweighing the camera's 0.15 m), placing them farther away than they are;
# such a return now refines a person only when it is no farther than them plus the camera
# point's error. That is a fix, taken whatever this measures; this spec measures what it
# changed on the study seeds, and is the reference for the variants after it. (The commit's
# other fixes, outside lockstep and for missing manifests or scans, change nothing here.)
description: "turn_away_near_small with the tracks fixed (commit 5f1f56d: no sonar return in view moves a person from behind them)"
runs_root: runs/safety_study_default/fixed_tracks
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/fixed_tracks
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
