#!/usr/bin/env bash
# Body of `make test`: lint, every gtest and rostest (catkin run_tests), every ROS-free
# pytest, then one closing line summed over all of them. Exits non-zero on any failure.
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

section "gtest + rostest (catkin run_tests)"
# Build test binaries, then run the tests, one per core at a time: each rostest starts its
# own master on a free port (rostest picks it), and most of a rostest's time is spent
# waiting (start-up, lockstep ticks), so on this 2-core machine two at a time take 178 s
# against 381 s one at a time, with the same results.
jobs=$(nproc)
(cd catkin_ws && catkin_make tests -j"$jobs" >"$results/build_tests.log" 2>&1) ||
  { status=1; tail -50 "$results/build_tests.log"; }
(cd catkin_ws && catkin_make run_tests -j"$jobs") || status=1

section "pytest (ROS-free modules)"
/usr/bin/python3 -m pytest -q --junitxml="$results/pytest/pytest.xml" || status=1

section "make reproduce in small (tests/reproduce_smoke_test.py: 5 short runs through the stack)"
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/reproduce_smoke_test.py \
  --junitxml="$results/pytest/reproduce_smoke.xml" || status=1

section "make run (tests/run_script_test.py: exit codes, messages, kill and resume through run.sh)"
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/run_script_test.py \
  --junitxml="$results/pytest/run_script.xml" || status=1

section "make run RECORD=1, then make report (tests/report_smoke_test.py: the run report of a real bag)"
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/report_smoke_test.py \
  --junitxml="$results/pytest/report_smoke.xml" || status=1

section "make demo (tests/demo_script_test.py: a short demo and a Ctrl-C'd one, bag and report)"
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/demo_script_test.py \
  --junitxml="$results/pytest/demo_script.xml" || status=1

section "catkin_make install, then one episode from the install space (tests/install_smoke_test.py)"
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/install_smoke_test.py \
  --junitxml="$results/pytest/install_smoke.xml" || status=1

section "summary"
section_secs+=($((SECONDS - section_start)))
for i in "${!section_names[@]}"; do
  [ "${section_names[$i]}" = summary ] || printf '%6d s  %s\n' "${section_secs[$i]}" "${section_names[$i]}"
done
scripts/test_summary.py "$results" || status=1
exit $status
