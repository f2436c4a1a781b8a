<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_viz</name>
  <version>0.1.0</version>
  <description>rviz helpers of the EKF-DQN demo (make demo): viz_node draws the world file (walls, obstacles, targets), the people, the robot with its mission and the safety node's decision as markers; a ROS-free reader of the topics an rviz config shows, which the demo's rostest checks.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>ekf_dqn_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>
</package>
