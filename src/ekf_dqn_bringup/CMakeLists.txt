cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_bringup)

find_package(catkin REQUIRED)
catkin_package()

# launch/ and config/ are links to the repository's own folders (docs/architecture.md:
# layout); installed as real folders side by side, so every launch file's $(dirname)/../config
# finds the configs in an install space as it does in the repository.
get_filename_component(_pkg_real "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
get_filename_component(_repo "${_pkg_real}/../.." ABSOLUTE)
install(DIRECTORY ${_repo}/launch ${_repo}/config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
