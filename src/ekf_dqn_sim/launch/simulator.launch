<launch>
  <!-- The simulator alone: parameters from config/{sim,robot,sensors,datum}.yaml. -->
  <arg name="world" default="$(dirname)/../../../config/worlds/track.yaml"/>
  <arg name="config_dir" default="$(dirname)/../../../config"/>
  <arg name="mode" default="lockstep"/>
  <arg name="seed" default="0"/>
  <arg name="ns" default="/"/>
  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <node pkg="ekf_dqn_sim" type="simulator_node" name="simulator" output="screen" required="true">
      <rosparam file="$(arg config_dir)/sim.yaml" command="load"/>
      <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
      <rosparam file="$(arg config_dir)/sensors.yaml" command="load"/>
      <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
      <param name="world_file" value="$(arg world)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="seed" value="$(arg seed)"/>
    </node>
  </group>
</launch>
