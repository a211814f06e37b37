// Publishes the snake, its goal and the arena (pose, beta, state, goal, markers, joint states, TF), throttled
// to wall time and optionally paced to a real-time factor; keeps the simulated clock.
#ifndef SNAKE_DDQN_ROS_SNAKE_DISPLAY_H
#define SNAKE_DDQN_ROS_SNAKE_DISPLAY_H

#include <geometry_msgs/TransformStamped.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/real_time_pacer.h"
#include "snake_ddqn/ros/sim_clock.h"
#include "snake_ddqn/ros/wall_throttle.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace snake_ddqn
{
/// Wires a SnakeTask's physics steps to the display topics (relative to `nh`): snake/pose
/// (geometry_msgs/PoseStamped, the planar head pose the task's beta uses: head position, yaw-only
/// orientation), snake/beta (std_msgs/Float64 [deg], kept for existing users), snake/state
/// (snake_ddqn/SnakeState, REP 103 units), snake/goal (geometry_msgs/PointStamped, latched), snake/markers
/// (visualization_msgs/MarkerArray: every link as a box, the goal, the goal circle, the arena outline),
/// joint_states (sensor_msgs/JointState of the joints joint_1..joint_n [rad]) and the TF world_frame ->
/// base_frame (the head link's full pose; robot_state_publisher adds the other links from joint_states).
/// With obstacles (or the obstacle observation) also snake/scan (sensor_msgs/LaserScan, the head's range
/// sensor in scan_frame: the TF world_frame -> scan_frame at the head's nose, turned by the head's yaw only,
/// as the fan is horizontal) and the obstacles in snake/markers. Every other message is in world_frame; all
/// are stamped with the node's SimClock.
/// With the camera (camera.enabled) and a publish_rate above 0 also each frame of the task's camera as it is
/// taken (stamped then), when subscribed:
/// snake/camera/image_raw (sensor_msgs/Image rgb8) with snake/camera/camera_info through image_transport, and
/// snake/camera/depth/image_raw (32FC1 [m]), in the optical frame "<prefix>camera_optical_frame" that the URDF
/// hangs off the head (robot_state_publisher puts it on TF).
/// The range sensor's reading `ranges` [m] as a LaserScan in `frame` (+Inf: nothing within range_max, REP 117).
sensor_msgs::LaserScan laserScanMessage(const RangeSensorConfig& sensor, const std::vector<double>& ranges,
                                        const std::string& frame, const ros::Time& stamp);
/// The TF `world_frame` -> `scan_frame` of `world`'s head: at its nose, half a link high, turned by the head's
/// yaw only (the fan is horizontal).
geometry_msgs::TransformStamped scanTransform(const SnakeWorld& world, const SnakeBodyConfig& body,
                                              const std::string& world_frame, const std::string& scan_frame,
                                              const ros::Time& stamp);

class SnakeDisplay
{
public:
  /// Uses the params' task, snake body, publish_rate [Hz wall] (0 = never), real_time_factor (0 = as fast
  /// as possible), world_frame, base_frame and publish_clock (SimClock: throws ConfigError if /clock has
  /// another source).
  SnakeDisplay(ros::NodeHandle& nh, const CommonNodeParams& params);
  SnakeDisplay(const SnakeDisplay&) = delete;
  SnakeDisplay& operator=(const SnakeDisplay&) = delete;

  /// Makes `task` call this display after each of its physics steps. `task` must outlive the display or
  /// be detached with detach().
  void attach(SnakeTask& task);
  void detach(SnakeTask& task);
  /// After a physics step: sleeps to keep the real-time factor, publishes if the throttle allows (always at
  /// the first step after the goal moved, i.e. after a reset).
  void onPhysicsStep(const SnakeTask& task, const SnakeWorld& world);
  /// Publishes everything now, throttle or not (unless the rate is 0).
  void publishNow(const SnakeTask& task);
  /// Restart the real-time pacing (after a pause in the simulation, e.g. a checkpoint write).
  void restartPacing() { pacer_.restart(); }
  /// The stamp of a message about the simulation now (SimClock::stamp()).
  ros::Time stamp() const { return clock_.stamp(); }

  /// The marker array of `world` and the goal at (goal_x, goal_y) [m] (exposed for tests).
  visualization_msgs::MarkerArray makeMarkers(const SnakeWorld& world, double goal_x, double goal_y,
                                              const ros::Time& stamp) const;

private:
  void publish(const SnakeTask& task, const SnakeWorld& world);
  void publishScan(const SnakeTask& task, const SnakeWorld& world, const ros::Time& stamp);
  /// A frame of the task's camera, just taken.
  void publishFrame(const SnakeTask& task, const CameraFrame& frame);

  TaskConfig task_config_;
  SnakeBodyConfig body_;
  std::string world_frame_;
  std::string base_frame_;
  std::string scan_frame_;
  std::vector<std::string> joint_names_;
  SimClock clock_;
  ros::Publisher pose_pub_;
  ros::Publisher beta_pub_;
  ros::Publisher state_pub_;
  ros::Publisher joint_pub_;
  ros::Publisher goal_pub_;
  ros::Publisher markers_pub_;
  ros::Publisher scan_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  WallThrottle throttle_;
  RealTimePacer pacer_;
  double last_goal_x_;
  double last_goal_y_;
  double last_sim_time_ = 0.0;  ///< world time at the previous physics step [s]
  mutable std::size_t obstacle_markers_ = 0;  ///< obstacle markers shown: those beyond the current ones are deleted
  std::string optical_frame_;
  image_transport::ImageTransport image_transport_;
  image_transport::CameraPublisher camera_pub_;  ///< with the camera only
  image_transport::Publisher depth_pub_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_SNAKE_DISPLAY_H
