<?xml version="1.0"?>
<!-- A trained policy driving a snake robot (snake_controller): the file a lab edits. Point the remaps at the
     robot's topics, set its frames, its joint names, signs and zeros, its limits, and the policy file.
       roslaunch snake_ddqn robot.launch pose_topic:=/mocap/snake/pose command_topic:=/snake/arm_controller/command
     Goals: move_base_msgs/MoveBaseAction on move_base (any move_base client), or RViz's 2D Nav Goal on
     move_base_simple/goal. Status on controller/status; ~stop (std_srvs/Trigger) and emergency_stop
     (std_msgs/Bool) freeze the joint targets. docs/robot.md says what every parameter does. -->
<launch>
  <arg name="policy" default="checkpoint" doc="checkpoint (a policy file) | heuristic | avoider"/>
  <arg name="checkpoint" default="$(find snake_ddqn)/models/best.pt" doc="the policy file (models/obstacles.pt with task obstacles)"/>
  <arg name="task" default="paper" doc="loads config/tasks/&lt;task&gt;.yaml: the observation the policy was trained on (paper, obstacles)"/>
  <arg name="model" default="" doc="the physics model the policy was trained with (gait timing); empty: the default"/>
  <arg name="overrides" default="" doc="optional YAML of further parameters (snake, gaits, task, and the ones below)"/>
  <arg name="pose_source" default="pose" doc="pose (geometry_msgs/PoseStamped) | odometry (nav_msgs/Odometry) | tf (world_frame -> base_frame)"/>
  <arg name="pose_topic" default="pose" doc="the head's PoseStamped (pose_source pose)"/>
  <arg name="odom_topic" default="odom" doc="the head's Odometry (pose_source odometry)"/>
  <arg name="scan_topic" default="scan" doc="the head's LaserScan (the obstacle model and the avoider)"/>
  <arg name="joint_states_topic" default="joint_states" doc="the robot's JointState (tick joint_states: a command per message)"/>
  <arg name="command_type" default="trajectory" doc="trajectory (JointTrajectory, one point per command) | array (Float64MultiArray of positions)"/>
  <arg name="command_topic" default="$(eval 'joint_trajectory' if arg('command_type') == 'trajectory' else 'joint_group_command')" doc="where the joint targets go"/>
  <arg name="tick" default="joint_states" doc="joint_states | timer (a command every physics time step of ROS time)"/>
  <arg name="world_frame" default="odom" doc="the frame of the poses and goals (goals in another frame go through TF)"/>
  <arg name="base_frame" default="base_link" doc="the head's frame (pose_source tf)"/>
  <arg name="goal_tolerance" default="" doc="[m], at least the goal radius the policy was trained with; empty: that radius"/>
  <arg name="pose_timeout" default="" doc="[s] a pose older than this freezes the joints; empty: 0.5"/>
  <arg name="joint_speed_limit" default="" doc="[rad/s] on every command; empty: 10"/>
  <arg name="use_sim_time" default="false" doc="true: ROS time from /clock (snake_robot_sim)"/>
  <arg name="output" default="screen"/>
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost keeps it on this machine (docs/security.md)"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>
  <param if="$(arg use_sim_time)" name="/use_sim_time" type="bool" value="true"/>

  <node pkg="snake_ddqn" type="snake_controller" name="snake_controller" output="$(arg output)" required="true">
    <rosparam file="$(find snake_ddqn)/config/tasks/$(arg task).yaml" command="load"/>
    <rosparam if="$(eval arg('overrides') != '')" file="$(arg overrides)" command="load"/>
    <param name="policy" type="str" value="$(arg policy)"/>
    <param name="checkpoint" type="str" value="$(arg checkpoint)"/>
    <param name="pose_source" type="str" value="$(arg pose_source)"/>
    <param name="command_type" type="str" value="$(arg command_type)"/>
    <param name="tick" type="str" value="$(arg tick)"/>
    <param name="world_frame" type="str" value="$(arg world_frame)"/>
    <param name="base_frame" type="str" value="$(arg base_frame)"/>
    <param if="$(eval arg('model') != '')" name="model" type="str" value="$(arg model)"/>
    <param if="$(eval arg('goal_tolerance') != '')" name="goal_tolerance" type="double" value="$(arg goal_tolerance)"/>
    <param if="$(eval arg('pose_timeout') != '')" name="pose_timeout" type="double" value="$(arg pose_timeout)"/>
    <param if="$(eval arg('joint_speed_limit') != '')" name="joint_speed_limit" type="double" value="$(arg joint_speed_limit)"/>
    <!-- A robot whose joints are named or zeroed otherwise (model order, head first):
    <rosparam param="joint_names">[j1, j2, j3, j4, j5, j6, j7, j8, j9, j10]</rosparam>
    <rosparam param="joint_signs">[1, -1, 1, -1, 1, -1, 1, -1, 1, -1]</rosparam>
    <rosparam param="joint_offsets">[0, 0, 0, 0, 0, 0, 0, 0, 0, 0]</rosparam> -->
    <remap from="pose" to="$(arg pose_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="joint_states" to="$(arg joint_states_topic)"/>
    <remap from="joint_trajectory" to="$(arg command_topic)"/>
    <remap from="joint_group_command" to="$(arg command_topic)"/>
  </node>
</launch>
