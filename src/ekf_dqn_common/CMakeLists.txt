cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_common)

find_package(catkin REQUIRED COMPONENTS roscpp xmlrpcpp)

# Header-only: dependants get the include dir and roscpp / xmlrpcpp through catkin.
catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS roscpp xmlrpcpp
)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
