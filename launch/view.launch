<?xml version="1.0"?>
<!-- RViz on the snake: markers (links, goal, 1 m goal circle, arena), head pose and TF in frame world.
     Start it next to train.launch or evaluate.launch (use real_time_factor:=1.0 there to watch in real time).
       roslaunch snake_ddqn view.launch -->
<launch>
  <arg name="rviz_config" default="$(find snake_ddqn)/config/snake_ddqn.rviz"/>
  <node pkg="rviz" type="rviz" name="snake_ddqn_rviz" args="-d $(arg rviz_config)" output="log"/>
</launch>
