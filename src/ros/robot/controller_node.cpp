// snake_controller: RobotController over ROS topics, TF, an action and services.
#include "snake_ddqn/ros/robot/controller_node.h"

#include <std_msgs/Float64MultiArray.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "snake_ddqn/RobotControllerStatus.h"
#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/ros/node_main.h"
#include "snake_ddqn/ros/node_policy.h"

namespace snake_ddqn
{
namespace
{
double yawOf(const geometry_msgs::Quaternion& q)
{
  return eulerZyx(q.x, q.y, q.z, q.w).yaw;
}
}  // namespace

ControllerNode::ControllerNode(const ros::NodeHandle& nh, const ControllerNodeParams& params)
  : nh_(nh), params_(params)
{
  policy_ = loadNodePolicy(params_.policy, params_.checkpoint, params_.heuristic_threshold,
                           observationEncoder(params_.task), kGaitCount, sensingRecordOf(params_.task.goal_sensing),
                           params_);
  controller_ = std::make_unique<RobotController>(params_.snake, params_.gaits, params_.task, *policy_,
                                                  params_.controller, params_.joints);
  controller_->setNavigation(params_.navigation);  // before the scan's subscription: the planner reads it
  ROS_INFO("snake_controller: policy %s, goal tolerance %.3f m, a decision every %d physics steps of %.6f s",
           params_.policy.c_str(), controller_->goalTolerance(), controller_->stepsPerAction(),
           controller_->commandPeriod());

  // Poses and scans on their own queue and thread: a tick waiting for a decision's pose must not block them.
  ros::NodeHandle sensors(nh_);
  sensors.setCallbackQueue(&sensor_queue_);
  if (params_.pose_source == "pose")
    pose_sub_ = sensors.subscribe("pose", 100, &ControllerNode::onPose, this, ros::TransportHints().tcpNoDelay());
  else if (params_.pose_source == "odometry")
    pose_sub_ = sensors.subscribe("odom", 100, &ControllerNode::onOdometry, this, ros::TransportHints().tcpNoDelay());
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, sensors);
  if (controller_->usesRanges())
    scan_sub_ = sensors.subscribe("scan", 10, &ControllerNode::onScan, this, ros::TransportHints().tcpNoDelay());
  sensor_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &sensor_queue_);
  sensor_spinner_->start();

  if (params_.command_type == "trajectory")
    command_pub_ = nh_.advertise<trajectory_msgs::JointTrajectory>("joint_trajectory", 10);
  else
    command_pub_ = nh_.advertise<std_msgs::Float64MultiArray>("joint_group_command", 10);
  status_pub_ = nh_.advertise<snake_ddqn::RobotControllerStatus>("controller/status", 10, true);
  if (controller_->navigator())
  {
    navigation_ = std::make_unique<NavigationPublisher>(nh_, params_.world_frame);
    ROS_INFO("snake_controller: steering by the plan (navigation enabled): snake/map, snake/plan in %s",
             params_.world_frame.c_str());
  }
  stop_srv_ = ros::NodeHandle("~").advertiseService("stop", &ControllerNode::onStop, this);
  emergency_stop_sub_ = nh_.subscribe("emergency_stop", 10, &ControllerNode::onEmergencyStop, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 10, &ControllerNode::onSimpleGoal, this);
  if (params_.tick == "joint_states")
    joint_states_sub_ = nh_.subscribe("joint_states", 10, &ControllerNode::onJointStates, this,
                                      ros::TransportHints().tcpNoDelay());
  else
    timer_ = nh_.createTimer(ros::Duration(controller_->commandPeriod()), &ControllerNode::onTimer, this);
  action_ = std::make_unique<actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>>(nh_, "move_base", false);
  action_->registerGoalCallback([this] { onGoal(); });
  action_->registerPreemptCallback([this] { onPreempt(); });
  action_->start();
  publishStatus(ros::Time::now());
}

ControllerNode::~ControllerNode()
{
  if (sensor_spinner_)
    sensor_spinner_->stop();
}

void ControllerNode::spin(const std::function<bool()>& should_stop)
{
  ros::WallRate rate(100.0);
  while (ros::ok() && !should_stop())
    rate.sleep();
}

void ControllerNode::addPose(const ros::Time& stamp, const geometry_msgs::Pose& pose)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->addPose(StampedPose{ stamp.toSec(), HeadPose{ pose.position.x, pose.position.y, yawOf(pose.orientation) } });
  }
  pose_arrived_.notify_all();
}

void ControllerNode::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg)
{
  addPose(msg->header.stamp, msg->pose);
}

void ControllerNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg)
{
  addPose(msg->header.stamp, msg->pose.pose);
}

void ControllerNode::readTfPose()
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_buffer_.lookupTransform(params_.world_frame, params_.base_frame, ros::Time(0));
  }
  catch (const tf2::TransformException&)
  {
    return;  // none yet: the watchdog counts the silence
  }
  geometry_msgs::Pose pose;
  pose.position.x = t.transform.translation.x;
  pose.position.y = t.transform.translation.y;
  pose.orientation = t.transform.rotation;
  addPose(t.header.stamp, pose);
}

void ControllerNode::onScan(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  std::vector<double> ranges(msg->ranges.begin(), msg->ranges.end());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->addScan(msg->header.stamp.toSec(), ranges);
  }
  pose_arrived_.notify_all();
}

void ControllerNode::onJointStates(const sensor_msgs::JointState::ConstPtr& msg)
{
  tick(msg->header.stamp);
}

void ControllerNode::onTimer(const ros::TimerEvent& event)
{
  tick(event.current_real);
}

bool ControllerNode::startGoal(const geometry_msgs::PoseStamped& goal, std::string& error)
{
  PlanePoint target{ goal.pose.position.x, goal.pose.position.y };
  if (!goal.header.frame_id.empty() && goal.header.frame_id != params_.world_frame)
  {
    geometry_msgs::TransformStamped t;
    try
    {
      t = tf_buffer_.lookupTransform(params_.world_frame, goal.header.frame_id, ros::Time(0), ros::Duration(0.5));
    }
    catch (const tf2::TransformException& e)
    {
      error = "the goal's frame '" + goal.header.frame_id + "' has no transform to '" + params_.world_frame + "': " + e.what();
      return false;
    }
    // p_world = R p + t, R of the unit quaternion q (the goal's height is dropped: the snake moves on the plane).
    const auto& q = t.transform.rotation;
    const double x = goal.pose.position.x, y = goal.pose.position.y, z = goal.pose.position.z;
    target.x = (1 - 2 * (q.y * q.y + q.z * q.z)) * x + 2 * (q.x * q.y - q.w * q.z) * y + 2 * (q.x * q.z + q.w * q.y) * z +
               t.transform.translation.x;
    target.y = 2 * (q.x * q.y + q.w * q.z) * x + (1 - 2 * (q.x * q.x + q.z * q.z)) * y + 2 * (q.y * q.z - q.w * q.x) * z +
               t.transform.translation.y;
  }
  if (stop_latched_)
  {
    error = "emergency stop is held (emergency_stop: false releases it)";
    return false;
  }
  if (params_.pose_source == "tf")
    readTfPose();
  std::lock_guard<std::mutex> lock(mutex_);
  // The gait clock starts now, or at the newest pose when that is newer (in lockstep the robot's time stands
  // still until commanded, and a pose of its present may be in before its /clock); the first decision reads
  // the pose of the start, waiting for it if it is late. Never an older pose: a stand-in placed elsewhere
  // since it was taken (~reset_episode) would be decided on at its old place.
  const double now = ros::Time::now().toSec();
  const auto newest = controller_->newestPoseStamp();
  const double start = newest && *newest > now ? *newest : now;
  controller_->start(target, start);
  goal_started_ = true;
  waited_for_decision_ = -1.0;
  return true;
}

void ControllerNode::onGoal()
{
  const auto goal = action_->acceptNewGoal();
  std::string error;
  if (!startGoal(goal->target_pose, error))
  {
    action_->setAborted(move_base_msgs::MoveBaseResult(), error);
    ROS_WARN("snake_controller: goal refused: %s", error.c_str());
    return;
  }
  goal_from_action_ = true;
  ROS_INFO("snake_controller: new goal (%.3f, %.3f) in %s", goal->target_pose.pose.position.x,
           goal->target_pose.pose.position.y, goal->target_pose.header.frame_id.c_str());
  tick(ros::Time::now());
}

void ControllerNode::onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg)
{
  std::string error;
  if (action_->isActive())
    action_->setPreempted(move_base_msgs::MoveBaseResult(), "replaced by a goal on move_base_simple/goal");
  if (!startGoal(*msg, error))
  {
    ROS_WARN("snake_controller: goal refused: %s", error.c_str());
    return;
  }
  goal_from_action_ = false;
  tick(ros::Time::now());
}

void ControllerNode::onPreempt()
{
  stopGoal("the goal was cancelled or preempted");
}

void ControllerNode::onEmergencyStop(const std_msgs::Bool::ConstPtr& msg)
{
  if (!msg->data)
  {
    stop_latched_.reset();
    return;
  }
  stop_latched_ = ros::Time::now();
  stopGoal("emergency stop");
}

bool ControllerNode::onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
{
  response.success = stopGoal("~stop") == ControllerState::ACTIVE;
  response.message = response.success ? "stopped: the joint targets hold" : "no goal was active; the targets hold";
  return true;
}

ControllerState ControllerNode::stopGoal(const std::string& reason)
{
  ControllerState before;
  ros::Time stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    before = controller_->status().state;
    controller_->stop(ControllerState::STOPPED, reason);
    // The sensor thread ticks at the joint states' stamps, which can be a physics step ahead of /clock: a stop
    // ticked at ros::Time::now() would look older than the last command, which was decided before it.
    stamp = std::max(ros::Time::now(), last_tick_);
  }
  tick(stamp);
  return before;
}

void ControllerNode::tick(const ros::Time& now)
{
  if (params_.pose_source == "tf")
    readTfPose();
  JointCommand command;
  bool changed = false, decided = false;
  std::optional<nav_msgs::OccupancyGrid> map;
  std::optional<nav_msgs::Path> plan;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    last_tick_ = std::max(last_tick_, now);
    const double t = now.toSec();
    // A decision whose pose is on its way: wait for it (lockstep), so the gait switches at its phase. Once
    // per decision: a pose that did not come within pose_wait is late (latency, a drop), and in lockstep
    // more waits would not bring it, only more commands do.
    if (controller_->waitingForPose(t) && controller_->nextDecisionStamp() != waited_for_decision_)
    {
      waited_for_decision_ = controller_->nextDecisionStamp();
      pose_arrived_.wait_for(lock, std::chrono::duration<double>(params_.pose_wait),
                             [&] { return !controller_->waitingForPose(t); });
    }
    const ControllerState before = controller_->status().state;
    if (before != ControllerState::ACTIVE && before == last_state_ && !goal_started_)
      return;  // holding already: the robot's controllers keep the last targets
    command = controller_->tick(t);
    changed = controller_->status().state != last_state_ || goal_started_;
    goal_started_ = false;
    decided = controller_->status().actions != last_actions_;
    last_state_ = controller_->status().state;
    last_actions_ = controller_->status().actions;
    // The map and the plan of a decision that ran the navigator (every one but a missed one), stamped with
    // the pose it read; made under the lock, published after it.
    const Navigator* navigator = controller_->navigator();
    if (navigation_ && navigator && controller_->status().navigation &&
        controller_->status().last_decision_stamp != published_navigation_stamp_)
    {
      published_navigation_stamp_ = controller_->status().last_decision_stamp;
      const ros::Time stamp(published_navigation_stamp_);
      map = occupancyGridMessage(navigator->grid(), params_.world_frame, stamp);
      plan = pathMessage(navigator->plan(), params_.world_frame, stamp);
    }
  }
  if (map && plan)
    navigation_->publish(*map, *plan);
  publishCommand(command, now);
  if (changed || decided)
    publishStatus(now);
  if (changed && last_state_ != ControllerState::ACTIVE)
    finishAction();
}

void ControllerNode::publishCommand(const JointCommand& command, const ros::Time& stamp)
{
  if (params_.command_type == "trajectory")
  {
    trajectory_msgs::JointTrajectory msg;
    msg.header.stamp = stamp;
    msg.joint_names = command.names;
    trajectory_msgs::JointTrajectoryPoint point;
    point.positions = command.positions;
    point.velocities = command.velocities;
    point.time_from_start = ros::Duration(controller_->commandPeriod());
    msg.points.push_back(point);
    command_pub_.publish(msg);
  }
  else
  {
    std_msgs::Float64MultiArray msg;
    msg.data = command.positions;
    command_pub_.publish(msg);
  }
}

void ControllerNode::publishStatus(const ros::Time& stamp)
{
  snake_ddqn::RobotControllerStatus msg;
  std::lock_guard<std::mutex> lock(mutex_);
  const ControllerStatus& s = controller_->status();
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.world_frame;
  msg.state = controllerStateName(s.state);
  msg.reason = s.reason;
  msg.holding = s.state != ControllerState::ACTIVE;
  msg.goal.x = controller_->goal().x;
  msg.goal.y = controller_->goal().y;
  msg.goal_tolerance = controller_->goalTolerance();
  msg.distance_to_goal = s.distance;
  msg.beta = s.beta_deg * M_PI / 180.0;
  msg.gait = gaitName(controller_->currentGait());
  msg.last_action = s.last_action;
  msg.actions = s.actions;
  msg.late_decisions = s.late_decisions;
  msg.missed_decisions = s.missed_decisions;
  msg.limited_commands = s.limited_commands;
  msg.navigation = s.navigation.has_value();
  if (s.local_goal)
  {
    msg.local_goal.x = s.local_goal->x;
    msg.local_goal.y = s.local_goal->y;
  }
  if (s.navigation)
  {
    msg.plans = s.navigation->plans;
    msg.fallback_actions = s.navigation->fallback_actions;
    msg.recoveries = s.navigation->recoveries;
    msg.grid_path_actions = s.navigation->grid_path_actions;
  }
  status_pub_.publish(msg);
}

void ControllerNode::finishAction()
{
  ControllerStatus s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = controller_->status();
  }
  ROS_INFO("snake_controller: %s after %d actions: %s", controllerStateName(s.state), s.actions, s.reason.c_str());
  if (!goal_from_action_ || !action_->isActive())
    return;
  const move_base_msgs::MoveBaseResult result;
  if (s.state == ControllerState::SUCCEEDED)
    action_->setSucceeded(result, s.reason);
  else if (s.state == ControllerState::STOPPED && action_->isPreemptRequested())
    action_->setPreempted(result, s.reason);
  else
    action_->setAborted(result, s.reason);
}

int runControllerNode()
{
  return runNode<ControllerNode, ControllerNodeParams>("snake_controller", controllerNodeParamsFromYaml,
                                                       [](ControllerNode& node) { node.spin(nodeShouldStop); });
}

}  // namespace snake_ddqn
