cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_learning)

find_package(catkin REQUIRED)

# Installs the ROS-free ekf_dqn_learning module and its ROS glue, ekf_dqn_learning_ros
# (both under src/), via setup.py.
catkin_python_setup()

catkin_package()

catkin_install_python(
  PROGRAMS
  nodes/learner_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# The committed policy that launch/demo.launch drives with (models/README.md).
install(DIRECTORY models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# The module's unit tests are plain pytest files (test/test_*.py); `make test` runs them
# with pytest directly, so nothing is registered here.
