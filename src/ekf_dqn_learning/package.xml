<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_learning</name>
  <version>0.1.0</version>
  <description>Learner of the EKF-DQN stack: DQN, EKF-DQN(p) and tabular Q-learning agents, replay memory, state features, the paper's reward, training loop, run folders, metrics and the score plot. The ekf_dqn_learning Python module is ROS-free; the ROS node wraps it. Sweeps and reports over finished runs are ekf_dqn_experiments.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>ekf_dqn_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-threadpoolctl</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-pyproj</exec_depend>

  <test_depend>python3-pytest</test_depend>
</package>
