<?xml version="1.0"?>
<!-- RViz on one snake: its body (RobotModel from robot_description and TF), markers (links, goal, 1 m goal
     circle, arena) and head pose, in its world frame. Start it next to train.launch or evaluate.launch (use
     real_time_factor:=1.0 there to watch in real time); ns picks one snake of evaluate_all.launch.
       roslaunch snake_ddqn view.launch
       roslaunch snake_ddqn view.launch ns:=wooden        (evaluate_all.launch's wooden snake) -->
<launch>
  <arg name="rviz_config" default="$(find snake_ddqn)/config/snake_ddqn.rviz" doc="RViz display configuration (topics relative to ns)"/>
  <arg name="ns" default="/" doc="namespace of the snake to show (evaluate_all.launch: its terrain); / = the top level (train.launch, evaluate.launch)"/>
  <arg name="world_frame" default="$(eval (arg('ns').strip('/') + '/odom') if arg('ns').strip('/') else 'odom')" doc="RViz's fixed frame: the snake's world frame; default &lt;ns&gt;/odom as evaluate_all.launch names it"/>
  <!-- ROS 1 has no authentication: by default the node is reachable from this machine only (it advertises
       localhost and accepts topic connections on the loopback interface). Set ROS_HOSTNAME or ROS_IP, or this
       argument, to another address only on a trusted network (docs/security.md). -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost (the default when neither ROS_HOSTNAME nor ROS_IP is set) keeps it on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <!-- In the snake's namespace: the relative topics of the RViz config and robot_description resolve there. -->
  <group ns="$(arg ns)">
    <node pkg="rviz" type="rviz" name="snake_ddqn_rviz" args="-d $(arg rviz_config) -f $(arg world_frame)" output="log"/>
  </group>
</launch>
