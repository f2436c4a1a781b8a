<launch>
  <!-- The simulator alone, with a task's tick and sensor rates (included by sim_ekf.launch).
       roslaunch launch/simulator.launch world:=$PWD/config/worlds/track_people.yaml -->
  <arg name="task" default="default" doc="config/tasks/TASK/simulator.yaml"/>
  <arg name="world" default="$(dirname)/../config/worlds/track.yaml"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="mode" default="lockstep" doc="lockstep | realtime"/>
  <arg name="cmd_vel" default="cmd_vel" doc="the command topic the base obeys"/>
  <arg name="output" default="log"/>
  <arg name="people_yield" default="" doc="true/false overrides config/sim.yaml people_yield"/>
  <arg name="real_time_factor" default="" doc="realtime: sim s per wall s; empty: config/sim.yaml's"/>
  <arg name="realtime_auto_reset" default=""
       doc="realtime: true/false, start the next episode by itself; empty: config/sim.yaml's"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="ekf_dqn_sim" type="simulator_node" name="simulator" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/sim.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/sensors.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/tasks/$(arg task)/simulator.yaml" command="load"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="mode" value="$(arg mode)"/>
    <param if="$(eval arg('people_yield') != '')" name="people_yield"
           value="$(arg people_yield)" type="bool"/>
    <param if="$(eval arg('real_time_factor') != '')" name="real_time_factor"
           value="$(arg real_time_factor)" type="double"/>
    <param if="$(eval arg('realtime_auto_reset') != '')" name="realtime_auto_reset"
           value="$(arg realtime_auto_reset)" type="bool"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
