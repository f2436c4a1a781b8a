<launch>
  <!-- The camera safety node: nav/cmd_vel -> (gated) cmd_vel, safety/status.
       enabled:=false makes it a pass-through (ablations). -->
  <arg name="enabled" default="true"/>
  <arg name="lockstep" default="true" doc="wait for each tick's manifest and frame"/>
  <arg name="model" default="$(find ekf_dqn_safety)/models/person_near.yaml"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="clear_frames" default="" doc="overrides config/safety/safety_node.yaml"/>
  <arg name="output" default="log"/>

  <node pkg="ekf_dqn_safety" type="safety_node" name="safety" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/safety/safety_node.yaml" command="load"/>
    <param name="enabled" value="$(arg enabled)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="model" value="$(arg model)"/>
    <param if="$(eval arg('clear_frames') != '')" name="clear_frames"
           value="$(arg clear_frames)" type="int"/>
  </node>
</launch>
