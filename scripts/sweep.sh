#!/usr/bin/env bash
# Body of `make study` / `make reproduce`: run every run of SPEC, N at a time, then write
# its report. Rerunning after an interruption reruns only the unfinished runs.
#   scripts/sweep.sh SPEC N REPORT_SCRIPT
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u
spec="$1" jobs="$2" report="$3"
/usr/bin/python3 scripts/experiments.py "$spec" --jobs "$jobs"
/usr/bin/python3 "scripts/$report" "$spec"
