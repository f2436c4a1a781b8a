cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_viz)

find_package(catkin REQUIRED)

# Installs the ROS-free ekf_dqn_viz module (under src/) via setup.py.
catkin_python_setup()

catkin_package()

catkin_install_python(
  PROGRAMS
  nodes/viz_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# The module's unit tests are plain pytest files (test/test_*.py); `make test` runs them
# with pytest directly, so nothing is registered here.
