<?xml version="1.0"?>
<!-- The paper's Table II: one policy on all five terrains (concrete, default, metallic, mud, wooden), one
     evaluate_node per terrain in its own namespace (/<terrain>/evaluation/episode, /<terrain>/snake/...),
     then one summary table printed by evaluation_table and written to
     output_dir/table.txt. The launch ends when the table is printed.
       roslaunch snake_ddqn evaluate_all.launch
       roslaunch snake_ddqn evaluate_all.launch policy:=heuristic episodes:=20 -->
<launch>
  <!-- An argument left empty leaves its parameter unset: evaluate_node's default applies (see evaluate.launch). -->
  <arg name="checkpoint" default="" doc="used with policy checkpoint; empty: the package's models/best.pt"/>
  <arg name="episodes" default="" doc="episodes per terrain; empty: the node's default (Table II's 50)"/>
  <arg name="policy" default="checkpoint" doc="checkpoint (greedy) | heuristic | random"/>
  <arg name="output_dir" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/snake_ddqn/eval/' + arg('policy'))" doc="the CSV files of every terrain and table.txt; default $ROS_HOME/snake_ddqn/eval/&lt;policy&gt; ($ROS_HOME: ~/.ros unless set)"/>
  <arg name="terrains_file" default="" doc="terrain definitions by name; empty: the package's config/terrains.yaml"/>
  <arg name="model" default="" doc="physics model: a name in config/models/ (box_240hz: the previous 240 Hz model) or a YAML file; empty: the default model (config/snake.yaml, config/gaits.yaml)"/>
  <arg name="seed" default="" doc="episode seeds, the same for every policy; empty: the node's default"/>
  <arg name="config" default="$(find snake_ddqn)/config/ddqn.yaml" doc="training: max_episode_steps is the step limit"/>
  <arg name="task" default="paper" doc="loads config/tasks/&lt;task&gt;.yaml over config: paper (the paper's obstacle-free task) or obstacles (the range sensor's state, random static obstacles)"/>
  <arg name="map" default="" doc="an obstacle layout of obstacles_file (random_static, random_moving, random_blocking, random_blocking_moving, random_walls_moving, wall_gap, pegboard, corridor_bend, crossing...); empty: the task's (none for paper, random_walls_moving for obstacles)"/>
  <arg name="obstacles_file" default="" doc="obstacle layouts by name; empty: the package's config/obstacles.yaml"/>
  <arg name="overrides" default="" doc="optional YAML of further parameters (snake, gaits, task, training...), for every terrain"/>
  <arg name="heuristic_threshold_deg" default="" doc="dead band of the heuristic policy [deg]; empty: the node's default"/>
  <arg name="publish_rate" default="2.0" doc="per terrain; low, five simulations share the CPU"/>
  <arg name="use_sim_time" default="false" doc="true: set /use_sim_time; the node of clock_terrain publishes /clock"/>
  <arg name="clock_terrain" default="mud" doc="with use_sim_time: the one terrain whose node is the clock source"/>
  <arg name="timeout" default="0" doc="give up on the table after this long [s]; 0 = wait for every terrain"/>
  <arg name="machine" default="" doc="roslaunch &lt;machine&gt; to run this launch file's nodes on (declared in another launch file given on the same command line, as scripts/run.sh --machines does); empty: this machine"/>

  <!-- ROS 1 has no authentication: by default every node here is reachable from this machine only
       (docs/security.md); passed on to each evaluate.launch. -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the nodes advertise to their peers; localhost keeps them on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <group ns="concrete">
    <include file="$(find snake_ddqn)/launch/evaluate.launch" pass_all_args="true">
      <arg name="terrain" value="concrete"/>
      <!-- Its own TF tree: concrete/odom -> concrete/base_link -> concrete/link_1 ... -->
      <arg name="world_frame" value="concrete/odom"/>
      <arg name="base_frame" value="concrete/base_link"/>
      <arg name="publish_clock" value="$(eval arg('use_sim_time') and arg('clock_terrain') == 'concrete')"/>
      <arg name="required" value="false"/>
      <arg name="output" value="log"/>
    </include>
  </group>
  <group ns="default">
    <include file="$(find snake_ddqn)/launch/evaluate.launch" pass_all_args="true">
      <arg name="terrain" value="default"/>
      <!-- Its own TF tree: default/odom -> default/base_link -> default/link_1 ... -->
      <arg name="world_frame" value="default/odom"/>
      <arg name="base_frame" value="default/base_link"/>
      <arg name="publish_clock" value="$(eval arg('use_sim_time') and arg('clock_terrain') == 'default')"/>
      <arg name="required" value="false"/>
      <arg name="output" value="log"/>
    </include>
  </group>
  <group ns="metallic">
    <include file="$(find snake_ddqn)/launch/evaluate.launch" pass_all_args="true">
      <arg name="terrain" value="metallic"/>
      <!-- Its own TF tree: metallic/odom -> metallic/base_link -> metallic/link_1 ... -->
      <arg name="world_frame" value="metallic/odom"/>
      <arg name="base_frame" value="metallic/base_link"/>
      <arg name="publish_clock" value="$(eval arg('use_sim_time') and arg('clock_terrain') == 'metallic')"/>
      <arg name="required" value="false"/>
      <arg name="output" value="log"/>
    </include>
  </group>
  <group ns="mud">
    <include file="$(find snake_ddqn)/launch/evaluate.launch" pass_all_args="true">
      <arg name="terrain" value="mud"/>
      <!-- Its own TF tree: mud/odom -> mud/base_link -> mud/link_1 ... -->
      <arg name="world_frame" value="mud/odom"/>
      <arg name="base_frame" value="mud/base_link"/>
      <arg name="publish_clock" value="$(eval arg('use_sim_time') and arg('clock_terrain') == 'mud')"/>
      <arg name="required" value="false"/>
      <arg name="output" value="log"/>
    </include>
  </group>
  <group ns="wooden">
    <include file="$(find snake_ddqn)/launch/evaluate.launch" pass_all_args="true">
      <arg name="terrain" value="wooden"/>
      <!-- Its own TF tree: wooden/odom -> wooden/base_link -> wooden/link_1 ... -->
      <arg name="world_frame" value="wooden/odom"/>
      <arg name="base_frame" value="wooden/base_link"/>
      <arg name="publish_clock" value="$(eval arg('use_sim_time') and arg('clock_terrain') == 'wooden')"/>
      <arg name="required" value="false"/>
      <arg name="output" value="log"/>
    </include>
  </group>

  <node pkg="snake_ddqn" type="evaluation_table.py" name="evaluation_table" machine="$(arg machine)" output="screen" required="true">
    <param name="output_dir" type="str" value="$(arg output_dir)"/>
    <param name="policy" type="str" value="$(arg policy)"/>
    <rosparam param="terrains">[concrete, default, metallic, mud, wooden]</rosparam>
    <param name="timeout" type="double" value="$(arg timeout)"/>
  </node>
</launch>
