// snake_controller: the trained policy drives a snake robot through standard ROS interfaces (RobotController
// in rl/robot/ does the work). Goals in: move_base_msgs/MoveBaseAction on move_base, geometry_msgs/PoseStamped
// on move_base_simple/goal (RViz's 2D Nav Goal), transformed into ~world_frame through TF. Head pose in: a
// PoseStamped on pose, a nav_msgs/Odometry on odom, or TF (~pose_source). A sensor_msgs/LaserScan on scan
// for the obstacle model and the avoider. Joint targets out: trajectory_msgs/JointTrajectory on
// joint_trajectory or std_msgs/Float64MultiArray on joint_group_command (~command_type), one per
// sensor_msgs/JointState on joint_states or per physics step of ROS time (~tick). Safety: ~stop
// (std_srvs/Trigger), emergency_stop (std_msgs/Bool, true stops), the pose watchdog; every hold is on
// controller/status (snake_ddqn/RobotControllerStatus, latched) and in the action's result text. With the
// planner (the run's navigation.enabled) the map and the plan of each decision on snake/map and snake/plan.
#ifndef SNAKE_DDQN_ROS_ROBOT_CONTROLLER_NODE_H
#define SNAKE_DDQN_ROS_ROBOT_CONTROLLER_NODE_H

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "snake_ddqn/rl/robot/robot_controller.h"
#include "snake_ddqn/ros/navigation_messages.h"
#include "snake_ddqn/ros/node_params.h"

namespace snake_ddqn
{
class ControllerNode
{
public:
  /// Loads the policy (a ConfigError for one that does not fit the task's observation) and only then
  /// advertises and subscribes.
  ControllerNode(const ros::NodeHandle& nh, const ControllerNodeParams& params);
  ~ControllerNode();
  ControllerNode(const ControllerNode&) = delete;
  ControllerNode& operator=(const ControllerNode&) = delete;

  /// Serves goals until `should_stop` says so.
  void spin(const std::function<bool()>& should_stop);

private:
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void addPose(const ros::Time& stamp, const geometry_msgs::Pose& pose);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onJointStates(const sensor_msgs::JointState::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onGoal();
  void onPreempt();
  void onEmergencyStop(const std_msgs::Bool::ConstPtr& msg);
  bool onStop(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// One command period at `now`: waits up to ~pose_wait for a decision's pose, ticks, publishes the
  /// command (a hold once, when the state changes to one), reports the status and ends the action.
  void tick(const ros::Time& now);
  /// Stops the goal (~stop, emergency_stop, a cancel) for `reason` and ticks at now, or at the last tick's time
  /// when that is later; returns the state before the stop.
  ControllerState stopGoal(const std::string& reason);
  /// Starts a goal given in `goal`'s frame; false (and `error`) when it cannot be transformed.
  bool startGoal(const geometry_msgs::PoseStamped& goal, std::string& error);
  void readTfPose();
  void publishCommand(const JointCommand& command, const ros::Time& stamp);
  void publishStatus(const ros::Time& stamp);
  void finishAction();

  ros::NodeHandle nh_;
  ControllerNodeParams params_;
  std::unique_ptr<Policy> policy_;
  std::mutex mutex_;  ///< guards controller_ (pose and scan callbacks on their own thread)
  std::condition_variable pose_arrived_;
  std::unique_ptr<RobotController> controller_;
  std::unique_ptr<NavigationPublisher> navigation_;  ///< with the planner
  ControllerState last_state_ = ControllerState::IDLE;
  ros::Time last_tick_;  ///< the latest time a tick ran at [s]
  int last_actions_ = -1;
  double waited_for_decision_ = -1.0;  ///< the stamp of the last decision waited for [s]
  double published_navigation_stamp_ = -1.0;  ///< the decision stamp of the last map and plan published [s]
  bool goal_started_ = false;  ///< a goal started since the last tick: its first state is a change even when
                               ///< it ends at once in the state the previous goal ended in

  bool goal_from_action_ = false;  ///< the running goal came through move_base (else move_base_simple)
  std::optional<ros::Time> stop_latched_;  ///< emergency stop held: no goal starts

  ros::CallbackQueue sensor_queue_;  ///< poses and scans, served by their own spinner while tick waits
  std::unique_ptr<ros::AsyncSpinner> sensor_spinner_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber pose_sub_, scan_sub_, joint_states_sub_, simple_goal_sub_, emergency_stop_sub_;
  ros::Publisher command_pub_, status_pub_;
  ros::ServiceServer stop_srv_;
  ros::Timer timer_;
  std::unique_ptr<actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>> action_;
};

/// snake_controller's main after ros::init (NoSigintHandler); the exit codes of common/exit_codes.h.
int runControllerNode();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_ROBOT_CONTROLLER_NODE_H
