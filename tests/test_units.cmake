# The repository's pytest files as test units beside the gtests and rostests, so that one
# `ctest -j` (scripts/run_tests.sh) schedules every test of `make test` in one pool.
#
# COST is a unit's seconds on the 2-core reference machine: ctest starts the costliest
# first, so a long unit never starts last and stretches the run. ctest keeps the times it
# measures (build/Testing/Temporary/CTestCostData.txt) and prefers them once it has them;
# these values only order a fresh build's first run.
# This folder is linked into catkin_ws/src: resolve the link before taking its parent.
get_filename_component(tests_dir ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
get_filename_component(repo_root ${tests_dir} DIRECTORY)

# add_pytest_unit(NAME COST ARGS...): `pytest ARGS` from the repository root (pytest.ini),
# with its JUnit file where catkin's run_tests.py looks for it.
function(add_pytest_unit name cost)
  set(results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${name}.xml)
  string(REPLACE ";" " " pytest_args "${ARGN}")
  catkin_run_tests_target(pytest ${name} pytest-${name}.xml
    COMMAND "/usr/bin/python3 -m pytest -q -p no:cacheprovider --junitxml=${results} ${pytest_args}"
    WORKING_DIRECTORY ${repo_root})
  set_tests_properties(_ctest_${PROJECT_NAME}_pytest_${name} PROPERTIES COST ${cost})
endfunction()

# The ROS-free unit tests (pytest.ini's testpaths), in units of 10-30 s of CPU so that the
# pool can spread them over the cores: the two run-report files (each draws its figures
# again and again), the learner's package, the repository's tests/ folder, and every other
# package. Folders and `--ignore` instead of lists of files, so that a new test file is in
# a unit without anyone registering it.
set(report_bag src/ekf_dqn_experiments/test/test_report_bag.py)
set(report_damaged_bag src/ekf_dqn_experiments/test/test_report_damaged_bag.py)
add_pytest_unit(report_bag 30 ${report_bag})
add_pytest_unit(report_damaged_bag 30 ${report_damaged_bag})
add_pytest_unit(learning_unit_tests 35 src/ekf_dqn_learning)
add_pytest_unit(repository_unit_tests 30 tests)
add_pytest_unit(unit_tests 15 src --ignore=src/ekf_dqn_learning --ignore=${report_bag}
  --ignore=${report_damaged_bag})

# The script tests: make run, make report, make demo, make reproduce in small, and an
# episode from the install space (run_tests.sh makes that install space before ctest).
add_pytest_unit(reproduce_smoke 120 tests/reproduce_smoke_test.py)
add_pytest_unit(run_script 45 tests/run_script_test.py)
add_pytest_unit(demo_script 35 tests/demo_script_test.py)
add_pytest_unit(report_smoke 21 tests/report_smoke_test.py)
add_pytest_unit(install_smoke 16 tests/install_smoke_test.py)

# The system tests that take longest (name:seconds, as above); the rest cost little.
foreach(entry learner_runs:70 learner_inputs:12 learner_failure:34 demo_topics:27
    ekf_bag_mounting:26 ekf_bag:14 ekf_bag_datum:13 safety_camera_stop:13
    safety_camera_stop_sonar:13 safety_stack:11)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 test)
  list(GET entry 1 cost)
  get_filename_component(real_test_file ${tests_dir}/${test}.test REALPATH)
  string(REPLACE "/" "_" test_name ${real_test_file})
  set_tests_properties(_ctest_${PROJECT_NAME}_rostest_${test_name} PROPERTIES COST ${cost})
endforeach()
