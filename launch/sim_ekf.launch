<launch>
  <!-- Simulator + EKF in lockstep (included by navigation.launch; tests drive it alone).
       Both obey the same command topic: the one the base actually receives. -->
  <arg name="task" default="default"/>
  <arg name="world" default="$(dirname)/../config/worlds/track.yaml"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="ekf" default="true"/>
  <arg name="cmd_vel" default="cmd_vel"/>
  <arg name="output" default="log"/>
  <arg name="people_yield" default=""/>
  <!-- realtime (launch/demo.launch): the simulator runs on the wall clock; the EKF keeps its
       lockstep tick rule, which the realtime simulator's stamps and manifests still follow. -->
  <arg name="mode" default="lockstep" doc="simulator mode: lockstep | realtime"/>
  <arg name="real_time_factor" default=""/>
  <arg name="realtime_auto_reset" default=""/>

  <include file="$(dirname)/simulator.launch">
    <arg name="task" value="$(arg task)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="realtime_auto_reset" value="$(arg realtime_auto_reset)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="cmd_vel" value="$(arg cmd_vel)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="people_yield" value="$(arg people_yield)"/>
  </include>

  <node if="$(arg ekf)" pkg="ekf_dqn_estimation" type="ekf_node" name="ekf" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/ekf.yaml" command="load"/>
    <!-- The horizons are control ticks apart: the EKF reads the simulator's own period
         (config/tasks/TASK/simulator.yaml), so the tick is set in one place. -->
    <param name="prediction/period" value="simulator/control_period"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <param name="mode" value="lockstep"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
