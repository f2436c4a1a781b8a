#!/usr/bin/env bash
# Body of `make test`: lint, then every gtest, rostest and pytest unit in one ctest pool,
# then one closing line summed over all of them. Exits non-zero on any failure.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"

results="$PWD/catkin_ws/build/test_results"
rm -rf "$results"
mkdir -p "$results"
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u

status=0
# The pool runs more test units than there are cores, and OpenBLAS's extra threads spin
# (sched_yield) between the small products of every numpy process: on this 2-core machine
# one run report spent 1.5 s of CPU that way. One thread each; a test that is about BLAS
# threads sets its own. The learner runs one thread unless told otherwise anyway.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
# How many test units run at once (make test TEST_JOBS=N).
TEST_JOBS=${TEST_JOBS:-$(($(nproc) * 2))}
# Wall time per section, printed with the summary: which part of `make test` costs what.
section_names=() section_secs=() section_start=$SECONDS
section() {
  [ ${#section_names[@]} -eq 0 ] || section_secs+=($((SECONDS - section_start)))
  section_names+=("$1")
  section_start=$SECONDS
  echo "== $1"
}
section "lint"
scripts/lint.py --junit "$results/lint/lint.xml" || status=1

section "build the test binaries and the install space"
# Not tests, but what they need: the gtest binaries, and the install space that
# tests/install_smoke_test.py runs an episode from (made here, before the tests, because
# catkin_make writes to the build folder the running tests read).
(cd catkin_ws && catkin_make tests -j"$(nproc)" && catkin_make install -j"$(nproc)") \
  >"$results/build_tests.log" 2>&1 || { status=1; tail -50 "$results/build_tests.log"; }

section "every gtest, rostest and pytest unit (ctest -j$TEST_JOBS)"
# One pool for everything (tests/test_units.cmake registers the pytest files beside the
# gtests and rostests), costliest first. Most of a rostest's time is waiting (roscore and
# node start-up, lockstep ticks): at $TEST_JOBS at a time on this 2-core machine the cores
# stay busy. Each rostest starts its own master on a free port; each script test too.
# ctest's own verdicts go beside the results folder: the summary checks them against the
# units' result files (a unit can fail before it writes a failing case).
ctest_xml="$PWD/catkin_ws/build/ctest_results.xml"
ctest --test-dir catkin_ws/build -j"$TEST_JOBS" --output-on-failure --timeout 1200 \
  --output-junit "$ctest_xml" || status=1

section "summary"
section_secs+=($((SECONDS - section_start)))
for i in "${!section_names[@]}"; do
  [ "${section_names[$i]}" = summary ] || printf '%6d s  %s\n' "${section_secs[$i]}" "${section_names[$i]}"
done
scripts/test_summary.py "$results" --ctest "$ctest_xml" || status=1
exit $status
