<?xml version="1.0"?>
<!-- RViz on the snake: markers (links, goal, 1 m goal circle, arena), head pose and TF in frame world.
     Start it next to train.launch or evaluate.launch (use real_time_factor:=1.0 there to watch in real time).
       roslaunch snake_ddqn view.launch -->
<launch>
  <arg name="rviz_config" default="$(find snake_ddqn)/config/snake_ddqn.rviz" doc="RViz display configuration"/>
  <!-- ROS 1 has no authentication: by default the node is reachable from this machine only (it advertises
       localhost and accepts topic connections on the loopback interface). Set ROS_HOSTNAME or ROS_IP, or this
       argument, to another address only on a trusted network (README: Security). -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost (the default when neither ROS_HOSTNAME nor ROS_IP is set) keeps it on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <node pkg="rviz" type="rviz" name="snake_ddqn_rviz" args="-d $(arg rviz_config)" output="log"/>
</launch>
