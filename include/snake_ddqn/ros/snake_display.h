// Publishes the snake, its goal and the arena (pose, beta, goal, markers, TF), throttled to wall time and
// optionally paced to a real-time factor.
#ifndef SNAKE_DDQN_ROS_SNAKE_DISPLAY_H
#define SNAKE_DDQN_ROS_SNAKE_DISPLAY_H

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "snake_ddqn/ros/real_time_pacer.h"
#include "snake_ddqn/ros/wall_throttle.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/snake_task.h"

namespace snake_ddqn
{
/// Frame of every published pose, point and marker.
constexpr const char* kWorldFrame = "world";
/// Child frame of the TF world -> head.
constexpr const char* kHeadFrame = "snake_head";

/// Wires a SnakeTask's physics steps to the display topics (relative to `nh`): snake/pose
/// (geometry_msgs/PoseStamped, the planar head pose the task's beta uses: head position, yaw-only
/// orientation), snake/beta (std_msgs/Float64 [deg]), snake/goal (geometry_msgs/PointStamped, latched),
/// snake/markers (visualization_msgs/MarkerArray: every link as a box, the goal, the goal circle, the arena
/// outline) and the TF world -> snake_head. Stamps are wall time (ros::Time::now()).
class SnakeDisplay
{
public:
  /// \param publish_rate_hz display messages at most this often [Hz wall], 0 = never
  /// \param real_time_factor simulated / wall time, 0 = as fast as possible
  SnakeDisplay(ros::NodeHandle& nh, const TaskConfig& task, const SnakeBodyConfig& body, double publish_rate_hz,
               double real_time_factor);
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

  /// The marker array of `world` and the goal at (goal_x, goal_y) [m] (exposed for tests).
  visualization_msgs::MarkerArray makeMarkers(const SnakeWorld& world, double goal_x, double goal_y,
                                              const ros::Time& stamp) const;

private:
  void publish(const SnakeTask& task, const SnakeWorld& world);

  TaskConfig task_config_;
  SnakeBodyConfig body_;
  ros::Publisher pose_pub_;
  ros::Publisher beta_pub_;
  ros::Publisher goal_pub_;
  ros::Publisher markers_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  WallThrottle throttle_;
  RealTimePacer pacer_;
  double last_goal_x_;
  double last_goal_y_;
  double last_sim_time_ = 0.0;  ///< world time at the previous physics step [s]
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_SNAKE_DISPLAY_H
