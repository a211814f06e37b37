<?xml version="1.0"?>
<!-- Double-DQN training of the snake on one terrain (paper: mud). Progress on /training/progress; the snake on
     /snake/pose, /snake/beta, /snake/goal, /snake/markers and TF (roslaunch snake_ddqn view.launch to watch).
     Ctrl-C stops after the current step and writes latest.pt.
       roslaunch snake_ddqn train.launch terrain:=mud output_dir:=/tmp/run1
       roslaunch snake_ddqn train.launch output_dir:=/tmp/run1 resume:=true        (continue a run)
       roslaunch snake_ddqn train.launch overrides:=my_params.yaml                 (any section, merged) -->
<launch>
  <!-- An argument left empty leaves its parameter unset: the node's default applies (the config structs'
       defaults, printed with every value in effect when the node starts). -->
  <arg name="terrain" default="" doc="terrain name in terrains_file; empty: the node's default (the paper's mud)"/>
  <arg name="output_dir" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/snake_ddqn/train')" doc="best.pt, latest.pt, episodes.csv, steps.csv; default $ROS_HOME/snake_ddqn/train ($ROS_HOME: ~/.ros unless set)"/>
  <arg name="config" default="$(find snake_ddqn)/config/ddqn.yaml" doc="hyper-parameters (agent:, training:)"/>
  <arg name="overrides" default="" doc="optional YAML of further parameters (agent, training, snake, gaits, task...), loaded after config"/>
  <arg name="task" default="paper" doc="loads config/tasks/&lt;task&gt;.yaml over config: paper (the paper's obstacle-free task) or obstacles (the range sensor's state, random static obstacles)"/>
  <arg name="map" default="" doc="an obstacle layout of obstacles_file (random_static, random_moving, random_blocking, random_blocking_moving, random_walls_moving, wall_gap, pegboard, corridor_bend, crossing...); empty: the task's (none for paper, random_walls_moving for obstacles)"/>
  <arg name="obstacles_file" default="" doc="obstacle layouts by name; empty: the package's config/obstacles.yaml"/>
  <arg name="terrains_file" default="" doc="terrain definitions by name; empty: the package's config/terrains.yaml"/>
  <arg name="model" default="" doc="physics model: a name in config/models/ (box_240hz: the previous 240 Hz model) or a YAML file; empty: the default model (config/snake.yaml, config/gaits.yaml)"/>
  <arg name="resume" default="" doc="true: continue from output_dir/latest.pt; empty: the node's default (a new run)"/>
  <arg name="publish_rate" default="" doc="pose, markers and TF at most this often [Hz wall]; 0 = never; empty: the node's default"/>
  <arg name="real_time_factor" default="" doc="simulated / wall time; 0 = as fast as possible, 1 = real time; empty: the node's default"/>
  <arg name="world_frame" default="odom" doc="fixed frame of the snake's poses, markers and TF (REP 105)"/>
  <arg name="base_frame" default="base_link" doc="frame of the head link; the other links are &lt;prefix&gt;link_1.. where &lt;prefix&gt; is base_frame up to its last '/'"/>
  <arg name="use_sim_time" default="false" doc="true: set /use_sim_time and let this training publish /clock, the simulated time summed over episodes"/>
  <arg name="publish_clock" default="$(arg use_sim_time)" doc="the node publishes /clock (one clock source per ROS master)"/>
  <arg name="output" default="screen" doc="roslaunch output of the node: screen or log"/>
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
  <node pkg="snake_ddqn" type="train_node" name="train_node" machine="$(arg machine)" output="$(arg output)" required="true">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(find snake_ddqn)/config/tasks/$(arg task).yaml" command="load"/>
    <rosparam if="$(eval arg('overrides') != '')" file="$(arg overrides)" command="load"/>
    <param name="output_dir" type="str" value="$(arg output_dir)"/>
    <param name="world_frame" type="str" value="$(arg world_frame)"/>
    <param name="base_frame" type="str" value="$(arg base_frame)"/>
    <param name="publish_clock" type="bool" value="$(arg publish_clock)"/>
    <param if="$(eval arg('terrain') != '')" name="terrain" type="str" value="$(arg terrain)"/>
    <param if="$(eval arg('terrains_file') != '')" name="terrains_file" type="str" value="$(arg terrains_file)"/>
    <param if="$(eval arg('map') != '')" name="task/obstacles" type="str" value="$(arg map)"/>
    <param if="$(eval arg('obstacles_file') != '')" name="obstacles_file" type="str" value="$(arg obstacles_file)"/>
    <param if="$(eval arg('model') != '')" name="model" type="str" value="$(arg model)"/>
    <param if="$(eval arg('resume') != '')" name="resume" type="bool" value="$(arg resume)"/>
    <param if="$(eval arg('publish_rate') != '')" name="publish_rate" type="double" value="$(arg publish_rate)"/>
    <param if="$(eval arg('real_time_factor') != '')" name="real_time_factor" type="double" value="$(arg real_time_factor)"/>
  </node>
</launch>
