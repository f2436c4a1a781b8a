<launch>
  <!-- The camera safety node: nav/cmd_vel -> (gated) cmd_vel, safety/status.
       enabled:=false makes it a pass-through (ablations). -->
  <arg name="enabled" default="true"/>
  <arg name="lockstep" default="true" doc="wait for each tick's manifest and frame"/>
  <arg name="locator" default="" doc="near | columns | ssd | hog; empty: config/safety/safety_node.yaml's"/>
  <arg name="model" default="$(find ekf_dqn_safety)/models/person_near_small/person_near.yaml"
       doc="near / columns: the model's .yaml (default: the small classifier; models/person_near.yaml the full one)"/>
  <arg name="ssd_dir" default="$(find ekf_dqn_safety)/models"
       doc="ssd: the folder of ssdlite_person.pbtxt and ssdlite_person/ (scripts/fetch_ssd_model.sh)"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="clear_frames" default="" doc="overrides config/safety/safety_node.yaml"/>
  <arg name="use_sonar" default="" doc="true/false overrides config/safety/safety_node.yaml (false: a camera without a sonar ring)"/>
  <arg name="params" default="" doc="a YAML file of keys that override config/safety/safety_node.yaml's (studies)"/>
  <arg name="output" default="log"/>

  <node pkg="ekf_dqn_safety" type="safety_node" name="safety" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/safety/safety_node.yaml" command="load"/>
    <rosparam if="$(eval arg('params') != '')" file="$(arg params)" command="load"/>
    <param name="enabled" value="$(arg enabled)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="model" value="$(arg model)"/>
    <param if="$(eval arg('locator') != '')" name="locator" value="$(arg locator)"/>
    <param name="ssd/graph" value="$(arg ssd_dir)/ssdlite_person/frozen_inference_graph.pb"/>
    <param name="ssd/text_graph" value="$(arg ssd_dir)/ssdlite_person.pbtxt"/>
    <param if="$(eval arg('clear_frames') != '')" name="clear_frames"
           value="$(arg clear_frames)" type="int"/>
    <param if="$(eval arg('use_sonar') != '')" name="use_sonar" value="$(arg use_sonar)"
           type="bool"/>
  </node>
</launch>
