<launch>
  <!-- The whole stack, headless: simulator (lockstep) + EKF + learner.
       roslaunch launch/navigation.launch algo:=dqn seed:=3 episodes:=50 -->
  <arg name="algo" default="ekf_dqn_p1" doc="config/learner/ALGO.yaml"/>
  <arg name="seed" default="-1" doc="run seed; -1 keeps the config's"/>
  <arg name="episodes" default="0" doc="training episodes; 0 keeps the config's"/>
  <arg name="eval_episodes" default="-1" doc="greedy episodes of an evaluation; -1 keeps the config's"/>
  <arg name="evaluate" default="" doc="true/false: evaluate right after training; empty keeps the config's"/>
  <arg name="run_name" default="" doc="runs/RUN_NAME/; empty = the config run.name"/>
  <arg name="resume" default="false" doc="continue runs/RUN_NAME/ from its last checkpoint"/>
  <arg name="overwrite" default="false" doc="start runs/RUN_NAME/ afresh if it exists"/>
  <arg name="mode" default="train" doc="train | evaluate"/>
  <arg name="learner" default="true" doc="false: only simulator + EKF (tests drive them)"/>
  <arg name="ekf" default="true" doc="false: no EKF (DQN and Q-learning do not need it)"/>
  <arg name="task" default="default"
       doc="config/tasks/TASK/: control tick and EKF horizon period (default: 0.5 s; paper: 0.1 s)"/>
  <arg name="world" default="$(dirname)/../config/worlds/track.yaml"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="runs_root" default="$(dirname)/../runs"/>
  <arg name="record" default="false" doc="rosbag of the run into runs/RUN_NAME/run.bag"/>
  <arg name="output" default="log"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="ekf_dqn_sim" type="simulator_node" name="simulator" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/sim.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/sensors.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/tasks/$(arg task)/simulator.yaml" command="load"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="mode" value="lockstep"/>
    <!-- No safety node in this stack: the learner's command drives the base directly. -->
    <remap from="cmd_vel" to="nav/cmd_vel"/>
  </node>

  <node if="$(arg ekf)" pkg="ekf_dqn_estimation" type="ekf_node" name="ekf" output="$(arg output)"
        required="true">
    <rosparam file="$(arg config_dir)/ekf.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/tasks/$(arg task)/ekf.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <param name="mode" value="lockstep"/>
    <remap from="cmd_vel" to="nav/cmd_vel"/>
  </node>

  <node if="$(arg learner)" pkg="ekf_dqn_learning" type="learner_node" name="learner"
        output="screen" required="true">
    <param name="config" value="$(arg config_dir)/learner/$(arg algo).yaml"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="eval_episodes" value="$(arg eval_episodes)"/>
    <param if="$(eval arg('evaluate') != '')" name="evaluate_after_training"
           value="$(arg evaluate)" type="bool"/>
    <param name="run_name" value="$(arg run_name)"/>
    <param name="runs_root" value="$(arg runs_root)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="overwrite" value="$(arg overwrite)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>

  <!-- The bag goes beside the run's CSV; the folder may not exist yet when this starts. -->
  <arg name="bag_dir" value="$(eval arg('runs_root') + '/' + (arg('run_name') or arg('algo')))"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        launch-prefix="bash -c 'mkdir -p $(arg bag_dir) &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'"
        args="-O $(arg bag_dir)/run.bag --lz4
              /clock gps/fix imu/data wheel_odom sonar ground_truth/odom mission/status
              initialpose ekf/odom ekf/prediction nav/cmd_vel learner/episode tf tf_static"/>
</launch>
