<launch>
  <!-- EKF of the base. Relative topics: the args below remap them to any robot's, or push
       it into a namespace. mode:=event for live or bag data.
       roslaunch ekf_dqn_estimation ekf.launch mode:=event datum:=auto gps:=/fix imu:=/imu
         odom:=/odom cmd_vel:=/cmd_vel robot:=my_robot.yaml -->
  <arg name="config" default="$(dirname)/../../../config/ekf.yaml" doc="ekf_node parameters"/>
  <arg name="datum" default="$(dirname)/../../../config/datum.yaml"
       doc="YAML with datum/{latitude,longitude,altitude}, or auto: the first valid fix"/>
  <arg name="robot" default="$(dirname)/../../../config/robot.yaml"
       doc="YAML with robot/{wheel_radius,wheel_separation,max_wheel_speed} (cmd_vel limits), or none"/>
  <arg name="mode" default="lockstep"/>
  <arg name="gps" default="gps/fix" doc="sensor_msgs/NavSatFix"/>
  <arg name="imu" default="imu/data" doc="sensor_msgs/Imu"/>
  <arg name="odom" default="wheel_odom" doc="nav_msgs/Odometry (wheel odometry)"/>
  <arg name="cmd_vel" default="cmd_vel" doc="geometry_msgs/TwistStamped"/>
  <arg name="node_name" default="ekf_node"/>
  <arg name="output" default="screen"/>
  <!-- The stack runs on the simulator's /clock (docs/architecture.md); false for live data. -->
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="ekf_dqn_estimation" type="ekf_node" name="$(arg node_name)" output="$(arg output)"
        required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval arg('datum') != 'auto')" command="load" file="$(arg datum)"/>
    <param if="$(eval arg('datum') == 'auto')" name="datum" value="auto"/>
    <rosparam if="$(eval arg('robot') != 'none')" command="load" file="$(arg robot)"/>
    <param name="mode" value="$(arg mode)"/>
    <remap from="gps/fix" to="$(arg gps)"/>
    <remap from="imu/data" to="$(arg imu)"/>
    <remap from="wheel_odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
