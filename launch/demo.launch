<launch>
  <!-- The demo (make demo): a trained policy drives the people track in real time, with the
       EKF and the safety node on, for a person to watch (rviz:=true, or rviz -d
       config/rviz/demo.rviz against this master); a bag of it goes to runs/RUN_NAME/run.bag.
       The simulator runs on the wall clock (real_time_factor sim s per wall s) and never
       waits; the EKF, the safety node and the learner answer each tick by the lockstep tick
       rule, which its stamps and manifests still follow. The learner drives greedily
       (learner_node mode demo: no exploration, no learning).
       roslaunch launch/demo.launch rviz:=true duration:=120 -->
  <arg name="policy" default="$(find ekf_dqn_learning)/models/demo_policy.pt"
       doc="a policy file (scripts/export_policy.py) or a run's checkpoints/selected.pt or final.pt"/>
  <arg name="world" default="$(dirname)/../config/worlds/track_people.yaml"/>
  <arg name="task" default="default" doc="config/tasks/TASK/: the tick the policy was trained on"/>
  <arg name="duration" default="0"
       doc="sim s: no new episode starts after them (the one then running ends first); 0: until stopped"/>
  <arg name="episodes" default="0" doc="stop after this many episodes; 0: no limit"/>
  <arg name="seed" default="0" doc="seed of the demo's episodes (their starts, sensor noise)"/>
  <arg name="real_time_factor" default="1.0" doc="sim s per wall s"/>
  <arg name="run_name" default="demo" doc="runs/RUN_NAME/: episodes.csv, summary.json, run.bag"/>
  <arg name="runs_root" default="$(dirname)/../runs"/>
  <arg name="record" default="true" doc="rosbag of the demo into runs/RUN_NAME/run.bag"/>
  <arg name="rviz" default="false" doc="true: start rviz with config/rviz/demo.rviz (needs rviz and a display)"/>
  <arg name="safety_enabled" default="true" doc="false: the safety node passes every command"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="output" default="log"/>

  <include file="$(dirname)/sim_ekf.launch">
    <arg name="task" value="$(arg task)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="cmd_vel" value="cmd_vel"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="mode" value="realtime"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <!-- The learner starts every episode (sim/reset with its seed), as in lockstep. -->
    <arg name="realtime_auto_reset" value="false"/>
  </include>

  <include file="$(dirname)/safety.launch">
    <arg name="enabled" value="$(arg safety_enabled)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node pkg="ekf_dqn_learning" type="learner_node" name="learner" output="screen"
        required="true">
    <param name="mode" type="str" value="demo"/>
    <param name="policy" type="str" value="$(arg policy)"/>
    <param name="duration" type="double" value="$(arg duration)"/>
    <param name="episodes" type="int" value="$(arg episodes)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <param name="world_file" type="str" value="$(arg world)"/>
    <param name="run_name" type="str" value="$(arg run_name)"/>
    <param name="runs_root" type="str" value="$(arg runs_root)"/>
    <param name="safety" value="true"/>
  </node>

  <node pkg="ekf_dqn_viz" type="viz_node" name="viz" output="$(arg output)" required="true">
    <param name="world_file" type="str" value="$(arg world)"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(arg config_dir)/rviz/demo.rviz"/>

  <!-- What navigation.launch records, plus what the viewer sees (camera, markers): the bag
       replays the demo in rviz (rosbag play with its clock option, then rviz). -->
  <arg name="bag_dir" value="$(arg runs_root)/$(arg run_name)"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        launch-prefix="bash -c 'mkdir -p $(arg bag_dir) &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'"
        args="-O $(arg bag_dir)/run.bag --lz4
              /clock gps/fix imu/data wheel_odom sonar ground_truth/odom ground_truth/people mission/status
              initialpose ekf/odom ekf/prediction nav/cmd_vel cmd_vel safety/status learner/episode
              tf tf_static camera/rgb/image_raw viz/world viz/people viz/robot viz/safety"/>
</launch>
