<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_estimation</name>
  <version>0.1.0</version>
  <description>EKF of the differential-drive base (state x, y, yaw, v, omega) fusing GPS, IMU and wheel odometry, with p-step-ahead state prediction for EKF-DQN. ROS-free ekf_core library (Eigen, MRPT pose PDFs) and a thin ekf_node wrapper with a deterministic lockstep mode.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>ekf_dqn_common</depend>
  <depend>ekf_dqn_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>mrpt2</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>

  <test_depend>rosunit</test_depend>
  <test_depend>yaml-cpp</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslib</test_depend>
</package>
