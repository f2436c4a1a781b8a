<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services shared by the EKF-DQN navigation stack: mission status and tick manifest, EKF state predictions, safety status, episode summaries, episode and filter resets.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
