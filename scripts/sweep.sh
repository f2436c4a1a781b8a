#!/usr/bin/env bash
# Body of `make study` / `make reproduce`: run every run of SPEC, N at a time, then write
# its report. Rerunning after an interruption reruns only the unfinished runs.
#   scripts/sweep.sh SPEC N REPORT_SCRIPT
set -euo pipefail
# shellcheck source=scripts/ros_env.sh
source "$(dirname "$0")/ros_env.sh"
spec="$1" jobs="$2" report="$3"
/usr/bin/python3 scripts/experiments.py "$spec" --jobs "$jobs"
/usr/bin/python3 "scripts/$report" "$spec"
