// snake_robot_sim: a SnakeTask's world stepped with a controller's joint targets.
#include "snake_ddqn/ros/robot/robot_sim_node.h"

#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "snake_ddqn/ros/node_main.h"
#include "snake_ddqn/ros/snake_display.h"
#include "snake_ddqn/ros/snake_urdf.h"

namespace snake_ddqn
{
RobotSimNode::RobotSimNode(const ros::NodeHandle& nh, const RobotSimNodeParams& params)
  : nh_(nh)
  , params_(params)
  , task_(makeTask(params))
  , joints_(params.joints, JointLimits{})
  , faults_(params.faults, params.snake.physics.time_step, params.snake.jointCount())
  , clock_(true)
  , scan_frame_(scanFrame(params.base_frame))
{
  task_->reset(0);
  measurePose();
  for (const JointMapping& joint : params_.joints)
    joint_names_.push_back(joint.name);
  joint_states_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("pose", 10);
  if (task_->usesRangeSensor() || params_.task.observation == TaskObservation::OBSTACLES)
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  command_sub_ = nh_.subscribe("joint_trajectory", 10, &RobotSimNode::onTrajectory, this, ros::TransportHints().tcpNoDelay());
  array_sub_ = nh_.subscribe("joint_group_command", 10, &RobotSimNode::onArray, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = ros::NodeHandle("~").advertiseService("reset_episode", &RobotSimNode::onReset, this);
}

bool RobotSimNode::setCommand(const std::vector<std::string>& names, const std::vector<double>& positions,
                              const std::vector<double>& velocities, const ros::Time& answers)
{
  const std::size_t count = joint_names_.size();
  std::vector<double> robot_positions(count), robot_velocities(count, 0.0);
  // By name when named (in any order), else in the map's order.
  for (std::size_t k = 0; k < count; ++k)
  {
    std::size_t from = k;
    if (!names.empty())
    {
      from = names.size();
      for (std::size_t n = 0; n < names.size(); ++n)
        if (names[n] == joint_names_[k])
          from = n;
    }
    if (from >= positions.size())
    {
      ROS_WARN_THROTTLE(5.0, "snake_robot_sim: a command without joint '%s': ignored", joint_names_[k].c_str());
      return false;
    }
    robot_positions[k] = positions[from];
    if (from < velocities.size())
      robot_velocities[k] = velocities[from];
  }
  std::vector<double> model = joints_.toModel(robot_positions);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Lockstep: a stamped command answers the state of its stamp; one for an earlier state (sent again after
    // a state was repeated) would be a second step of the same moment.
    if (params_.mode == "lockstep" && !answers.isZero() && answers != clock_.stamp())
      return false;
    for (std::size_t k = 0; k < count; ++k)
      robot_velocities[k] *= joints_.joints()[k].sign;
    faults_.command(episode_step_, model, robot_velocities);
    ++commands_;
  }
  command_arrived_.notify_all();
  return true;
}

void RobotSimNode::onTrajectory(const trajectory_msgs::JointTrajectory::ConstPtr& msg)
{
  if (msg->points.empty())
    return;
  setCommand(msg->joint_names, msg->points.front().positions, msg->points.front().velocities, msg->header.stamp);
}

void RobotSimNode::onArray(const std_msgs::Float64MultiArray::ConstPtr& msg)
{
  setCommand({}, msg->data, {}, ros::Time());
}

bool RobotSimNode::onReset(snake_ddqn::ResetEpisode::Request& request, snake_ddqn::ResetEpisode::Response& response)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    response.episode_seed = episodeSeed(request.seed, static_cast<int>(request.episode));
    task_->reset(response.episode_seed);
    faults_.reset(response.episode_seed, std::vector<double>(joint_names_.size(), 0.0));
    episode_step_ = 0;
    // The new episode's first state one step after the last state: a pose of the old place and one of the
    // new never share a stamp (a controller's buffer would keep whichever came last).
    clock_.advance(params_.snake.physics.time_step);
    response.stamp = clock_.stamp();
    measurePose();
    stepped_commands_ = commands_;  // a command sent before the reset does not step the new episode
    const HeadPose head = task_->headPose();
    response.start.position.x = head.x;
    response.start.position.y = head.y;
    response.start.orientation.z = std::sin(0.5 * head.yaw);
    response.start.orientation.w = std::cos(0.5 * head.yaw);
    response.goal.x = task_->goalX();
    response.goal.y = task_->goalY();
  }
  response.success = true;
  response.message = "episode " + std::to_string(request.episode) + " of seed " + std::to_string(request.seed);
  publishState();
  return true;
}

void RobotSimNode::step()
{
  std::lock_guard<std::mutex> lock(mutex_);
  SnakeWorld& world = task_->worldForExternalControl();
  if (world.blownUp())
    return;
  const ServoTargets acting = faults_.servo(episode_step_);
  world.setJointTargets(acting.positions, acting.velocities);
  world.step();
  clock_.advance(world.snakeConfig().physics.time_step);
  ++episode_step_;
  measurePose();
}

void RobotSimNode::measurePose()
{
  // The planar pose: the head's position and its yaw (what motion capture gives of a marker on the head).
  const SnakeWorld& world = task_->worldForExternalControl();
  arrived_pose_ = faults_.pose(
      MeasuredPose{ episode_step_, clock_.seconds(), world.headX(), world.headY(), world.headYaw() });
}

void RobotSimNode::publishState()
{
  sensor_msgs::JointState joints;
  geometry_msgs::PoseStamped pose;
  geometry_msgs::TransformStamped head, scan_link;
  sensor_msgs::LaserScan scan;
  ros::Time stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const SnakeWorld& world = task_->worldForExternalControl();
    stamp = clock_.stamp();
    const std::vector<double> model = world.jointAngles();
    joints.header.stamp = stamp;
    joints.name = joint_names_;
    for (std::size_t k = 0; k < model.size(); ++k)
      joints.position.push_back(joints_.joints()[k].sign * model[k] + joints_.joints()[k].offset);
    if (arrived_pose_)
    {
      // Stamped with its capture (late by the pose latency); the clock's own stamp when it arrives at once.
      pose.header.stamp = ros::Time(arrived_pose_->time);
      pose.header.frame_id = params_.world_frame;
      pose.pose.position.x = arrived_pose_->x;
      pose.pose.position.y = arrived_pose_->y;
      pose.pose.orientation.z = std::sin(0.5 * arrived_pose_->yaw);
      pose.pose.orientation.w = std::cos(0.5 * arrived_pose_->yaw);
    }
    head.header = pose.header;
    head.child_frame_id = params_.base_frame;
    head.transform.translation.x = pose.pose.position.x;
    head.transform.translation.y = pose.pose.position.y;
    head.transform.rotation = pose.pose.orientation;
    if (scan_pub_)
    {
      scan_link = scanTransform(world, params_.snake.body, params_.world_frame, scan_frame_, stamp);
      scan = laserScanMessage(params_.task.range_sensor, world.rangeScan(params_.task.range_sensor), scan_frame_, stamp);
    }
  }
  // The pose (and scan) before the joint states: a controller that ticks on joint states has them first.
  const bool pose_arrived = !pose.header.frame_id.empty();
  if (pose_arrived)
    pose_pub_.publish(pose);
  // TF once per stamp (the state is repeated while idle; tf2 would warn of repeated data).
  const bool new_stamp = stamp != last_tf_stamp_;
  if (new_stamp && pose_arrived)
    tf_broadcaster_.sendTransform(head);
  if (scan_pub_)
  {
    if (new_stamp)
      tf_broadcaster_.sendTransform(scan_link);
    scan_pub_.publish(scan);
  }
  last_tf_stamp_ = stamp;
  joint_states_pub_.publish(joints);
}

void RobotSimNode::run(const std::function<bool()>& should_stop)
{
  publishState();
  const double dt = params_.snake.physics.time_step;
  auto next = std::chrono::steady_clock::now();
  int idle_waits = 0;
  while (ros::ok() && !should_stop())
  {
    if (params_.mode == "lockstep")
    {
      bool commanded = false;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // A step per command; without one the robot's time stands still (checked every 0.1 s for a stop).
        commanded = command_arrived_.wait_for(lock, std::chrono::milliseconds(100),
                                              [this] { return commands_ > stepped_commands_; });
        if (commanded)
          stepped_commands_ = commands_;
      }
      if (!commanded)
      {
        // The state again every 0.5 s: a command or a state lost before a connection was up (a controller
        // that started after us, a goal sent at once) would otherwise leave both waiting for ever.
        if (++idle_waits % 5 == 0)
          publishState();
        continue;
      }
      idle_waits = 0;
    }
    else
    {
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(dt));
      std::this_thread::sleep_until(next);
    }
    step();
    publishState();
  }
}

int runRobotSimNode()
{
  return runNode<RobotSimNode, RobotSimNodeParams>("snake_robot_sim", robotSimNodeParamsFromYaml,
                                                   [](RobotSimNode& node) { node.run(nodeShouldStop); });
}

}  // namespace snake_ddqn
