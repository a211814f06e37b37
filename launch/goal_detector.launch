<?xml version="1.0"?>
<!-- goal_detector_node: the goal (the plant) found in a camera's colour image + camera info and its registered
     depth image, published as snake_ddqn/GoalDetectionStamped on snake/goal_detection (docs/vision.md). Beside the
     simulated camera (evaluate.launch goal_detector:=true includes it) or on a robot's camera:
       roslaunch snake_ddqn goal_detector.launch
       roslaunch snake_ddqn goal_detector.launch image:=/camera/color/image_raw depth_image:=/camera/aligned_depth_to_color/image_raw mount_pitch_deg:=15 -->
<launch>
  <arg name="image" default="snake/camera/image_raw" doc="colour image (rgb8 or bgr8, image_transport); its camera_info is the topic beside it"/>
  <arg name="depth_image" default="snake/camera/depth/image_raw" doc="depth image registered to the colour image: 32FC1 [m] or 16UC1 [mm]"/>
  <arg name="detections" default="snake/goal_detection" doc="where the snake_ddqn/GoalDetectionStamped messages go"/>
  <arg name="detector" default="colour" doc="colour (the classical ColourGoalDetector) or learned (LearnedGoalDetector, weights:=)"/>
  <arg name="weights" default="$(find snake_ddqn)/models/goal_detector.pt" doc="the learned detector's weights (detector:=learned)"/>
  <arg name="camera_file" default="$(find snake_ddqn)/config/camera.yaml" doc="its mount and plant are the defaults (a CameraInfo carries neither)"/>
  <arg name="camera_overrides" default="" doc="space-separated YAML files whose camera sections merge over camera_file's (the simulator's run files: its mount); empty: none"/>
  <arg name="mount_pitch_deg" default="" doc="the camera's tilt on the head, positive down [deg]; empty: the files'"/>
  <arg name="output" default="screen" doc="roslaunch output of the node: screen or log"/>
  <arg name="required" default="false" doc="end the launch when the node ends"/>
  <arg name="machine" default="" doc="roslaunch &lt;machine&gt; to run the node on (declared in another launch file); empty: this machine"/>

  <!-- ROS 1 has no authentication: by default the node is reachable from this machine only (it advertises
       localhost and accepts topic connections on the loopback interface). Set ROS_HOSTNAME or ROS_IP, or this
       argument, to another address only on a trusted network (docs/security.md). -->
  <arg name="ros_hostname" default="$(eval optenv('ROS_HOSTNAME', optenv('ROS_IP', 'localhost')))"
       doc="address the node advertises to its peers; localhost (the default when neither ROS_HOSTNAME nor ROS_IP is set) keeps it on this machine"/>
  <env name="ROS_HOSTNAME" value="$(arg ros_hostname)"/>

  <node pkg="snake_ddqn" type="goal_detector_node" name="goal_detector_node" machine="$(arg machine)" output="$(arg output)" required="$(arg required)">
    <remap from="snake/camera/image_raw" to="$(arg image)"/>
    <remap from="snake/camera/depth/image_raw" to="$(arg depth_image)"/>
    <remap from="snake/goal_detection" to="$(arg detections)"/>
    <param name="detector" type="str" value="$(arg detector)"/>
    <param name="weights" type="str" value="$(arg weights)"/>
    <param name="camera_file" type="str" value="$(arg camera_file)"/>
    <rosparam param="camera_overrides" subst_value="true">$(eval str(arg('camera_overrides').split()))</rosparam>
    <param if="$(eval arg('mount_pitch_deg') != '')" name="mount/pitch" type="double" value="$(arg mount_pitch_deg)"/>
  </node>
</launch>
