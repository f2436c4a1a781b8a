<launch>
  <!-- The whole stack, headless: simulator (lockstep) + EKF + learner (+ safety node).
       roslaunch launch/navigation.launch algo:=dqn seed:=3 episodes:=50
       roslaunch launch/navigation.launch safety:=true world:=$PWD/config/worlds/track_people.yaml -->
  <arg name="algo" default="ekf_dqn_p1" doc="config/learner/ALGO.yaml"/>
  <arg name="seed" default="-1" doc="run seed; -1 keeps the config's"/>
  <arg name="episodes" default="0" doc="training episodes; 0 keeps the config's"/>
  <arg name="eval_episodes" default="-1" doc="greedy episodes of an evaluation; -1 keeps the config's"/>
  <arg name="evaluate" default="" doc="true/false: evaluate right after training; empty keeps the config's"/>
  <arg name="run_name" default="" doc="runs/RUN_NAME/; empty = the config run.name"/>
  <arg name="resume" default="false" doc="continue runs/RUN_NAME/ from its last checkpoint"/>
  <arg name="overwrite" default="false" doc="start runs/RUN_NAME/ afresh if it exists"/>
  <arg name="mode" default="train" doc="train | evaluate"/>
  <arg name="checkpoint" default="" doc="evaluate: this checkpoint instead of the run's own"/>
  <arg name="learner" default="true" doc="false: only simulator + EKF (tests drive them)"/>
  <arg name="ekf" default="true" doc="false: no EKF (DQN and Q-learning do not need it)"/>
  <arg name="task" default="default"
       doc="config/tasks/TASK/: control tick = EKF horizon period (default: 0.5 s; paper: 0.1 s)"/>
  <arg name="world" default="$(dirname)/../config/worlds/track.yaml"
       doc="a world file, e.g. config/worlds/track_people.yaml (people walking)"/>
  <arg name="config_dir" default="$(dirname)/../config"/>
  <arg name="runs_root" default="$(dirname)/../runs"/>
  <arg name="record" default="false" doc="rosbag of the run into runs/RUN_NAME/run.bag"/>
  <arg name="output" default="log"/>

  <arg name="safety" default="false"
       doc="true: the camera safety node gates the learner's command (nav/cmd_vel -> cmd_vel)"/>
  <arg name="safety_enabled" default="true" doc="false: the safety node passes every command"/>
  <arg name="safety_clear_frames" default="" doc="safety node ~clear_frames; empty: its config's"/>
  <arg name="safety_params" default="" doc="YAML of safety node keys overriding config/safety/safety_node.yaml's"/>
  <arg name="safety_locator" default="" doc="safety node ~locator (near | columns | ssd | hog); empty: its config's"/>
  <arg name="safety_model" default="$(find ekf_dqn_safety)/models/person_near_small/person_near.yaml"
       doc="safety node ~model (near / columns: the model's .yaml; default: the small classifier, models/person_near.yaml the full one)"/>
  <arg name="people_yield" default=""
       doc="true: people wait while their next step would touch the robot; empty: config/sim.yaml's"/>

  <!-- With the safety node, the base and the EKF obey its gated cmd_vel; without it, the
       learner's nav/cmd_vel directly. -->
  <include file="$(dirname)/sim_ekf.launch">
    <arg name="task" value="$(arg task)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="ekf" value="$(arg ekf)"/>
    <arg name="cmd_vel" value="$(eval 'cmd_vel' if arg('safety') else 'nav/cmd_vel')"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="people_yield" value="$(arg people_yield)"/>
  </include>

  <include if="$(arg safety)" file="$(dirname)/safety.launch">
    <arg name="enabled" value="$(arg safety_enabled)"/>
    <arg name="clear_frames" value="$(arg safety_clear_frames)"/>
    <arg name="params" value="$(arg safety_params)"/>
    <arg name="locator" value="$(arg safety_locator)"/>
    <arg name="model" value="$(arg safety_model)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <!-- String parameters are typed: RUN=42 names a folder "42", not an integer. The learner
       refuses parameters it does not know (src/ekf_dqn_learning/README.md). -->
  <node if="$(arg learner)" pkg="ekf_dqn_learning" type="learner_node" name="learner"
        output="screen" required="true">
    <param name="config" type="str" value="$(arg config_dir)/learner/$(arg algo).yaml"/>
    <rosparam file="$(arg config_dir)/datum.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/robot.yaml" command="load"/>
    <param name="world_file" type="str" value="$(arg world)"/>
    <param name="worlds_dir" type="str" value="$(arg config_dir)/worlds"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="eval_episodes" value="$(arg eval_episodes)"/>
    <param if="$(eval arg('evaluate') != '')" name="evaluate_after_training"
           value="$(arg evaluate)" type="bool"/>
    <param name="run_name" type="str" value="$(arg run_name)"/>
    <param name="runs_root" type="str" value="$(arg runs_root)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="overwrite" value="$(arg overwrite)"/>
    <param name="mode" type="str" value="$(arg mode)"/>
    <param name="checkpoint" type="str" value="$(arg checkpoint)"/>
    <param name="safety" value="$(arg safety)"/>
  </node>

  <!-- The bag goes beside the run's CSV; the folder may not exist yet when this starts. -->
  <arg name="bag_dir" value="$(eval arg('runs_root') + '/' + (arg('run_name') or arg('algo')))"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        launch-prefix="bash -c 'mkdir -p $(arg bag_dir) &amp;&amp; exec &quot;$0&quot; &quot;$@&quot;'"
        args="-O $(arg bag_dir)/run.bag --lz4
              /clock gps/fix imu/data wheel_odom sonar ground_truth/odom ground_truth/people mission/status
              initialpose ekf/odom ekf/prediction nav/cmd_vel cmd_vel safety/status learner/episode
              tf tf_static"/>
</launch>
