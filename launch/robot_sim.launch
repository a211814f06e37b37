<?xml version="1.0"?>
<!-- The simulator standing in for the robot (snake_robot_sim) with the controller of robot.launch driving it
   over ROS, under /use_sim_time (the stand-in publishes /clock):
       roslaunch snake_ddqn robot_sim.launch rviz:=true      (then a 2D Nav Goal in RViz)
       roslaunch snake_ddqn robot_sim.launch policy:=heuristic mode:=real_time
       roslaunch snake_ddqn robot_sim.launch task:=obstacles map:=dead_end_line checkpoint:=$(rospack find snake_ddqn)/models/obstacles.pt overrides:=$(rospack find snake_ddqn)/config/planner.yaml rviz:=true
     ~reset_episode of snake_robot_sim places an evaluation episode's start and goal (scripts/robot_eval.py). -->
<launch>
  <arg name="policy" default="checkpoint" doc="checkpoint | heuristic | avoider"/>
  <arg name="checkpoint" default="$(find snake_ddqn)/models/best.pt"/>
  <arg name="task" default="paper" doc="config/tasks/&lt;task&gt;.yaml for both nodes"/>
  <arg name="map" default="" doc="an obstacle layout (task obstacles); empty: the task's"/>
  <arg name="terrain" default="" doc="the stand-in's ground; empty: the node's default (mud)"/>
  <arg name="model" default=""/>
  <arg name="mode" default="lockstep" doc="lockstep (a physics step per command) | real_time"/>
  <arg name="command_type" default="trajectory"/>
  <arg name="faults" default="" doc="a file of a lab's faults for the stand-in (e.g. $(find snake_ddqn)/config/faults/lab.yaml); empty: none"/>
  <arg name="overrides" default="" doc="optional YAML for both nodes (e.g. $(find snake_ddqn)/config/planner.yaml: the controller steers by the plan, snake/map and snake/plan)"/>
  <arg name="pose_timeout" default="" doc="[s] the controller's watchdog; empty: robot.launch's default (0.5)"/>
  <arg name="rviz" default="false"/>
  <arg name="output" default="screen"/>
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the nodes advertise to their peers; localhost keeps them on this machine (docs/security.md)"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>
  <param name="/use_sim_time" type="bool" value="true"/>

  <node pkg="snake_ddqn" type="snake_robot_sim" name="snake_robot_sim" output="$(arg output)" required="true">
    <rosparam file="$(find snake_ddqn)/config/tasks/$(arg task).yaml" command="load"/>
    <rosparam if="$(eval arg('overrides') != '')" file="$(arg overrides)" command="load"/>
    <param name="mode" type="str" value="$(arg mode)"/>
    <rosparam if="$(eval arg('faults') != '')" file="$(arg faults)" command="load" ns="faults"/>
    <param if="$(eval arg('terrain') != '')" name="terrain" type="str" value="$(arg terrain)"/>
    <param if="$(eval arg('map') != '')" name="task/obstacles" type="str" value="$(arg map)"/>
    <param if="$(eval arg('model') != '')" name="model" type="str" value="$(arg model)"/>
  </node>
  <include file="$(find snake_ddqn)/launch/robot.launch">
    <arg name="policy" value="$(arg policy)"/>
    <arg name="checkpoint" value="$(arg checkpoint)"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="command_type" value="$(arg command_type)"/>
    <arg name="pose_timeout" value="$(arg pose_timeout)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="use_sim_time" value="true"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <param name="robot_description" command="$(eval 'rosrun snake_ddqn snake_urdf --config-dir ' + find('snake_ddqn') + '/config' + (' --model ' + arg('model') if arg('model') else ''))"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" output="log"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find snake_ddqn)/config/snake_ddqn.rviz"/>
</launch>
