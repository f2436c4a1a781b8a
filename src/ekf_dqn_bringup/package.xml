<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_bringup</name>
  <version>0.1.0</version>
  <description>The EKF-DQN stack as one package to launch: the repository's launch/ and config/ (every YAML: worlds, robot, datum, sensors, EKF, learner, tasks), found by $(find ekf_dqn_bringup) in a devel space and installed into its share folder by catkin_make install.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- The nodes navigation.launch and its parts start. -->
  <exec_depend>ekf_dqn_estimation</exec_depend>
  <exec_depend>ekf_dqn_learning</exec_depend>
  <exec_depend>ekf_dqn_safety</exec_depend>
  <exec_depend>ekf_dqn_sim</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
</package>
