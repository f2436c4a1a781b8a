#!/usr/bin/env bash
# Study for the people scenario, on evaluation seed 100 (the report uses 0): how long the
# safety node should hold its brake after the last person-near frame (~clear_frames: 2 is
# the default, 1 s at the 0.5 s tick). Results: docs/results/safety_study/*.md.
set -euo pipefail
# shellcheck source=scripts/ros_env.sh
source "$(dirname "$0")/ros_env.sh"
for frames in 2 4 8; do
  /usr/bin/python3 scripts/safety_scenario.py --eval-seed 100 --clear-frames "$frames" \
    --name "safety_study_clear$frames" --results docs/results/safety_study
done
