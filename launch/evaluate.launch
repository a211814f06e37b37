<?xml version="1.0"?>
<!-- Evaluation of one policy on one terrain, as in the paper's Table II: one /evaluation/episode per episode,
     CSV files output_dir/<terrain>_{episodes,summary}.csv, the snake on /snake/* and TF.
       roslaunch snake_ddqn evaluate.launch terrain:=wooden
       roslaunch snake_ddqn evaluate.launch policy:=heuristic episodes:=10 real_time_factor:=1.0
       roslaunch snake_ddqn evaluate.launch task:=obstacles map:=wall_gap real_time_factor:=1.0
       roslaunch snake_ddqn evaluate.launch overrides:=$(rospack find snake_ddqn)/config/camera_on.yaml goal_detector:=true real_time_factor:=1.0
     Included with a namespace by evaluate_all.launch (topics and the node move into it). -->
<launch>
  <!-- An argument left empty leaves its parameter unset: the node's default applies (the config structs'
       defaults, printed with every value in effect when the node starts). -->
  <arg name="terrain" default="" doc="terrain name in terrains_file; empty: the node's default (the paper's mud)"/>
  <arg name="checkpoint" default="" doc="used with policy checkpoint; empty: the package's models/best.pt (task obstacles: models/obstacles.pt)"/>
  <arg name="episodes" default="" doc="episodes to run; empty: the node's default (Table II's 50)"/>
  <arg name="policy" default="checkpoint" doc="checkpoint (greedy) | heuristic | avoider (the heuristic steered around obstacles) | random; also names output_dir's default"/>
  <arg name="output_dir" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/snake_ddqn/eval/' + arg('policy'))" doc="where the CSV files go: &lt;terrain&gt;_episodes.csv, &lt;terrain&gt;_summary.csv; default $ROS_HOME/snake_ddqn/eval/&lt;policy&gt; ($ROS_HOME: ~/.ros unless set)"/>
  <arg name="task" default="paper" doc="loads config/tasks/&lt;task&gt;.yaml over config: paper (the paper's obstacle-free task) or obstacles (the range sensor's state, random static obstacles)"/>
  <arg name="map" default="" doc="an obstacle layout of obstacles_file (random_static, random_moving, random_blocking, random_blocking_moving, random_walls_moving, wall_gap, pegboard, corridor_bend, crossing...); empty: the task's (none for paper, random_walls_moving for obstacles)"/>
  <arg name="obstacles_file" default="" doc="obstacle layouts by name; empty: the package's config/obstacles.yaml"/>
  <arg name="terrains_file" default="" doc="terrain definitions by name; empty: the package's config/terrains.yaml"/>
  <arg name="model" default="" doc="physics model: a name in config/models/ (box_240hz: the previous 240 Hz model) or a YAML file; empty: the default model (config/snake.yaml, config/gaits.yaml)"/>
  <arg name="seed" default="" doc="episode i starts from a reset seeded by (seed, i): same starts for every policy; empty: the node's default"/>
  <arg name="config" default="$(find snake_ddqn)/config/ddqn.yaml" doc="training: max_episode_steps is the step limit"/>
  <arg name="overrides" default="" doc="optional YAML of further parameters (snake, gaits, task, training...)"/>
  <arg name="heuristic_threshold_deg" default="" doc="dead band of the heuristic policy [deg]; empty: the node's default"/>
  <arg name="publish_rate" default="" doc="pose, markers and TF at most this often [Hz wall]; 0 = never; empty: the node's default"/>
  <arg name="real_time_factor" default="" doc="simulated / wall time; 0 = as fast as possible, 1 = real time; empty: the node's default"/>
  <arg name="required" default="true" doc="end the launch when the evaluation ends"/>
  <arg name="world_frame" default="odom" doc="fixed frame of the snake's poses, markers and TF (REP 105)"/>
  <arg name="base_frame" default="base_link" doc="frame of the head link; the other links are &lt;prefix&gt;link_1.. where &lt;prefix&gt; is base_frame up to its last '/'"/>
  <arg name="use_sim_time" default="false" doc="true: set /use_sim_time and let this evaluation publish /clock, the simulated time summed over episodes"/>
  <arg name="publish_clock" default="$(arg use_sim_time)" doc="the node publishes /clock (one clock source per ROS master)"/>
  <arg name="output" default="screen" doc="roslaunch output of the node: screen or log"/>
  <arg name="goal_detector" default="false" doc="true: goal_detector_node beside the simulated camera (switch the camera on in overrides, e.g. config/camera_on.yaml), the goal it sees on snake/goal_detection"/>
  <arg name="machine" default="" doc="roslaunch &lt;machine&gt; to run this launch file's nodes on (declared in another launch file given on the same command line, as scripts/run.sh --machines does); empty: this machine"/>

  <!-- ROS 1 has no authentication: by default the node is reachable from this machine only (it advertises
       localhost and accepts topic connections on the loopback interface). Set ROS_HOSTNAME or ROS_IP, or this
       argument, to another address only on a trusted network (docs/security.md). -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost (the default when neither ROS_HOSTNAME nor ROS_IP is set) keeps it on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <!-- The body of the node's own configuration, for robot_state_publisher (the links' TF from joint_states)
       and RViz's RobotModel. -->
  <param name="robot_description" command="$(eval 'rosrun snake_ddqn snake_urdf --config-dir ' + find('snake_ddqn') + '/config --base-frame ' + arg('base_frame') + (' --model ' + arg('model') if arg('model') else '') + ' --overrides ' + arg('config') + (' --overrides ' + arg('overrides') if arg('overrides') else ''))"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" machine="$(arg machine)" output="log"/>
  <param if="$(arg use_sim_time)" name="/use_sim_time" type="bool" value="true"/>
  <node pkg="snake_ddqn" type="evaluate_node" name="evaluate_node" machine="$(arg machine)" output="$(arg output)" required="$(arg required)">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(find snake_ddqn)/config/tasks/$(arg task).yaml" command="load"/>
    <rosparam if="$(eval arg('overrides') != '')" file="$(arg overrides)" command="load"/>
    <param name="policy" type="str" value="$(arg policy)"/>
    <param name="output_dir" type="str" value="$(arg output_dir)"/>
    <param name="world_frame" type="str" value="$(arg world_frame)"/>
    <param name="base_frame" type="str" value="$(arg base_frame)"/>
    <param name="publish_clock" type="bool" value="$(arg publish_clock)"/>
    <param if="$(eval arg('terrain') != '')" name="terrain" type="str" value="$(arg terrain)"/>
    <param if="$(eval arg('checkpoint') != '')" name="checkpoint" type="str" value="$(arg checkpoint)"/>
    <param if="$(eval arg('checkpoint') == '' and arg('task') == 'obstacles')" name="checkpoint" type="str" value="$(find snake_ddqn)/models/obstacles.pt"/>
    <param if="$(eval arg('episodes') != '')" name="episodes" type="int" value="$(arg episodes)"/>
    <param if="$(eval arg('terrains_file') != '')" name="terrains_file" type="str" value="$(arg terrains_file)"/>
    <param if="$(eval arg('map') != '')" name="task/obstacles" type="str" value="$(arg map)"/>
    <param if="$(eval arg('obstacles_file') != '')" name="obstacles_file" type="str" value="$(arg obstacles_file)"/>
    <param if="$(eval arg('model') != '')" name="model" type="str" value="$(arg model)"/>
    <param if="$(eval arg('seed') != '')" name="seed" type="int" value="$(arg seed)"/>
    <param if="$(eval arg('heuristic_threshold_deg') != '')" name="heuristic_threshold_deg" type="double" value="$(arg heuristic_threshold_deg)"/>
    <param if="$(eval arg('publish_rate') != '')" name="publish_rate" type="double" value="$(arg publish_rate)"/>
    <param if="$(eval arg('real_time_factor') != '')" name="real_time_factor" type="double" value="$(arg real_time_factor)"/>
  </node>
  <!-- The detector reads the camera's mount from the same files as the node and snake_urdf. -->
  <include if="$(arg goal_detector)" file="$(find snake_ddqn)/launch/goal_detector.launch">
    <arg name="camera_overrides" value="$(arg config) $(find snake_ddqn)/config/tasks/$(arg task).yaml $(arg overrides)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="machine" value="$(arg machine)"/>
    <arg name="ros_hostname" value="$(arg ros_hostname)"/>
  </include>
</launch>
