<?xml version="1.0"?>
<package format="2">
  <name>ekf_dqn_common</name>
  <version>0.1.0</version>
  <description>Header-only C++ helpers shared by the EKF-DQN nodes: the strict private-parameter reader (exact XmlRpc types, resolved names in every message, unknown keys rejected).</description>
  <maintainer email="team@ekf-dqn.invalid">EKF-DQN team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
</package>
