#!/usr/bin/env bash
# Body of `make run`: the main job, on the most complete stack that exists.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u
echo "make run: no runnable stack yet (only ekf_dqn_msgs is built); see README.md" >&2
exit 1
