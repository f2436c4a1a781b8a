#!/usr/bin/env bash
# Body of `make bench`: every benchmark, each printing its own table.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u
echo "make bench: no benchmarks yet" >&2
