<?xml version="1.0"?>
<!-- Evaluation of one policy on one terrain, as in the paper's Table II: one /evaluation/episode per episode,
     CSV files output_dir/<terrain>_{episodes,summary}.csv, the snake on /snake/* and TF.
       roslaunch snake_ddqn evaluate.launch terrain:=wooden
       roslaunch snake_ddqn evaluate.launch policy:=heuristic episodes:=10 real_time_factor:=1.0
     Included with a namespace by evaluate_all.launch (topics and the node move into it). -->
<launch>
  <arg name="terrain" default="mud" doc="terrain name in terrains_file"/>
  <arg name="checkpoint" default="$(find snake_ddqn)/models/best.pt" doc="used with policy checkpoint"/>
  <arg name="episodes" default="50" doc="episodes to run"/>
  <arg name="policy" default="checkpoint" doc="checkpoint (greedy) | heuristic | random"/>
  <arg name="output_dir" default="$(find snake_ddqn)/results/eval/$(arg policy)" doc="where the CSV files go: &lt;terrain&gt;_episodes.csv, &lt;terrain&gt;_summary.csv"/>
  <arg name="terrains_file" default="$(find snake_ddqn)/config/terrains.yaml" doc="terrain definitions by name"/>
  <arg name="seed" default="2021" doc="episode i starts from a reset seeded by (seed, i): same starts for every policy"/>
  <arg name="config" default="$(find snake_ddqn)/config/ddqn.yaml" doc="training: max_episode_steps is the step limit"/>
  <arg name="overrides" default="" doc="optional YAML of further parameters (snake, gaits, task, training...)"/>
  <arg name="heuristic_threshold" default="15.0" doc="dead band of the heuristic policy [deg]"/>
  <arg name="publish_rate" default="10.0" doc="pose, markers and TF at most this often [Hz wall]; 0 = never"/>
  <arg name="real_time_factor" default="0.0" doc="simulated / wall time; 0 = as fast as possible, 1 = real time"/>
  <arg name="required" default="true" doc="end the launch when the evaluation ends"/>
  <arg name="output" default="screen" doc="roslaunch output of the node: screen or log"/>

  <!-- ROS 1 has no authentication: by default the node is reachable from this machine only (it advertises
       localhost and accepts topic connections on the loopback interface). Set ROS_HOSTNAME or ROS_IP, or this
       argument, to another address only on a trusted network (README: Security). -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost (the default when neither ROS_HOSTNAME nor ROS_IP is set) keeps it on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <node pkg="snake_ddqn" type="evaluate_node" name="evaluate_node" output="$(arg output)" required="$(arg required)">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam if="$(eval arg('overrides') != '')" file="$(arg overrides)" command="load"/>
    <param name="terrain" type="str" value="$(arg terrain)"/>
    <param name="checkpoint" type="str" value="$(arg checkpoint)"/>
    <param name="episodes" type="int" value="$(arg episodes)"/>
    <param name="policy" type="str" value="$(arg policy)"/>
    <param name="output_dir" type="str" value="$(arg output_dir)"/>
    <param name="terrains_file" type="str" value="$(arg terrains_file)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="heuristic_threshold" type="double" value="$(arg heuristic_threshold)"/>
    <param name="publish_rate" type="double" value="$(arg publish_rate)"/>
    <param name="real_time_factor" type="double" value="$(arg real_time_factor)"/>
  </node>
</launch>
