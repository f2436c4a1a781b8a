cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_bringup)

find_package(catkin REQUIRED)
catkin_package()

# launch/ and config/ here are links to the repository's own folders (docs/architecture.md:
# layout), so $(find ekf_dqn_bringup) works in a devel space. install(DIRECTORY) would copy
# the links themselves: the real folders are installed side by side instead, so every launch
# file's $(dirname)/../config finds the configs in an install space too. catkin_lint cannot
# follow the computed path.
get_filename_component(_pkg_real "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
get_filename_component(_repo "${_pkg_real}/../.." ABSOLUTE)
#catkin_lint: ignore_once missing_directory external_directory
install(DIRECTORY ${_repo}/config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
#catkin_lint: ignore_once missing_directory external_directory
install(DIRECTORY ${_repo}/launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
