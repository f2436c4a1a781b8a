cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_system_tests)

find_package(catkin REQUIRED)
catkin_package()

# The test clients are ordinary nodes too (roslaunch finds them by package).
catkin_install_python(
  PROGRAMS
  nodes/msg_echo.py
  nodes/test_msgs_roundtrip.py
  nodes/test_ekf_with_sim.py
  nodes/test_ekf_bag.py
  nodes/test_ekf_bag_mounting.py
  nodes/test_ekf_bag_datum.py
  nodes/test_learner_failure.py
  nodes/test_learner_inputs.py
  nodes/test_learner_runs.py
  nodes/test_safety_gate.py
  nodes/test_safety_stack.py
  nodes/test_safety_realtime.py
  nodes/test_demo_topics.py
  nodes/test_sim_worlds.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every .test file here is a system test; adding one is enough to run it.
  file(GLOB system_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/*.test)
  foreach(test_file ${system_tests})
    # By real path: the .test files find ../launch and ../config with $(dirname), and
    # catkin_ws/src/ekf_dqn_system_tests is only a link to this folder.
    get_filename_component(real_test_file ${CMAKE_CURRENT_SOURCE_DIR}/${test_file} REALPATH)
    add_rostest(${real_test_file})
  endforeach()
  include(test_units.cmake)
endif()
