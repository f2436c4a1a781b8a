# Sourced by the entry-point scripts: run from the repository root, Debian's python3 first
# on PATH, and the workspace's ROS environment (catkin's setup scripts read unset variables).
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u
