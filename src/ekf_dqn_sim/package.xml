<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_sim</name>
  <version>0.1.0</version>
  <description>Bullet-based simulator of the EKF-DQN track: Pioneer 3-DX drive, targets, people, GPS/IMU/odometry/sonar/RGB-D sensor models and a lockstep ROS node.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>ekf_dqn_common</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>ekf_dqn_msgs</depend>
  <depend>bullet</depend>
  <depend>yaml-cpp</depend>
  <depend>mrpt2</depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
