<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_experiments</name>
  <version>0.1.0</version>
  <description>Experiments and reports over finished runs of the EKF-DQN stack: experiment sweeps (specs, what is left of each run, progress) and the safety scenario suite, how a roslaunch run ended, reading a sweep's finished run folders, the statistics of Section 6.2, the paper's Table 2 and the EKF-DQN vs DQN comparison, the learning study's table, Figures 9-12, the safety reports; and the run report from a run's rosbag (make report RUN=name): maps with the true path, GPS fixes, the EKF estimate with its covariance and predictions, safety interventions and contacts; the EKF's error against its own uncertainty; the episode table and score curve; a static index.html. Reads bags with the rosbag Python API, no ROS master.</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>ekf_dqn_learning</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>
</package>
