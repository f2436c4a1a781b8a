<launch>
  <!-- EKF of the base. Relative topics: push it into a namespace or remap to run it on
       any robot. mode:=event for live or bag data. -->
  <arg name="config" default="$(dirname)/../../../config/ekf.yaml"/>
  <arg name="datum" default="$(dirname)/../../../config/datum.yaml"/>
  <arg name="mode" default="lockstep"/>
  <arg name="output" default="screen"/>
  <!-- The stack runs on the simulator's /clock (docs/architecture.md); false for live data. -->
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="ekf_dqn_estimation" type="ekf_node" name="ekf_node" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" file="$(arg datum)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
</launch>
