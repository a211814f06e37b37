<?xml version="1.0"?>
<package format="3">
  <name>snake_ddqn</name>
  <version>0.1.0</version>
  <description>
    Motion planning for a snake robot with Double Deep Q-Learning: a Bullet physics snake
    (10 actuated joints), three gaits as the action space, terrains as YAML parameter sets,
    a libtorch Double-DQN agent and ROS 1 nodes for training and per-terrain evaluation.
  </description>
  <maintainer email="snake_ddqn@example.org">snake_ddqn developers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="website">https://example.org/snake_ddqn</url>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>xmlrpcpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>image_transport</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <!-- not in rosdistro: rosdep/snake_ddqn.yaml defines it (README: ROS) -->
  <depend>libtorch-dev</depend>

  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostopic</test_depend>
</package>
