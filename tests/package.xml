<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_system_tests</name>
  <version>0.1.0</version>
  <description>System and integration tests of the EKF-DQN stack: rostest launch files that bring up several nodes, and their Python clients.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- Everything the test nodes in nodes/ import or start. -->
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>rosparam</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>ekf_dqn_msgs</test_depend>
  <test_depend>ekf_dqn_sim</test_depend>
  <test_depend>ekf_dqn_estimation</test_depend>
  <test_depend>ekf_dqn_learning</test_depend>
  <test_depend>ekf_dqn_safety</test_depend>
  <test_depend>ekf_dqn_viz</test_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>genpy</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>
