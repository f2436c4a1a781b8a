<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_safety</name>
  <version>0.1.0</version>
  <description>Camera safety module of the EKF-DQN stack: an OpenCV-DNN classifier of RGB-D frames (person near or not) that gates the learner's command, with priority over it; the dataset generator (rendered by the simulator's camera model) and the training and ONNX export of the committed model.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>ekf_dqn_common</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>ekf_dqn_msgs</depend>
  <depend>ekf_dqn_sim</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>

  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-torchvision</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
