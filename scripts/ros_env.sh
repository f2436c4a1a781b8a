# Sourced by the entry-point scripts: run from the repository root, Debian's python3 first
# on PATH, and the workspace's ROS environment (catkin's setup scripts read unset variables).
# CATKIN_SPACE picks the workspace: devel (default, what `make build` makes) or install
# (catkin_make install's, e.g. the Docker image's).
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="/usr/bin:$PATH"
case "${CATKIN_SPACE:-devel}" in
  devel | install) ;;
  *) echo "CATKIN_SPACE must be devel or install, got '$CATKIN_SPACE'" >&2; exit 2 ;;
esac
[ -f "catkin_ws/${CATKIN_SPACE:-devel}/setup.bash" ] || {
  echo "no catkin_ws/${CATKIN_SPACE:-devel}/setup.bash: build the workspace first (make build)" >&2
  exit 2
}
set +u
# shellcheck disable=SC1090
source "catkin_ws/${CATKIN_SPACE:-devel}/setup.bash"
set -u
