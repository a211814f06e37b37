#include "snake_ddqn/ros/snake_display.h"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float64.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "snake_ddqn/SnakeState.h"
#include "snake_ddqn/ros/camera_messages.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/ros/snake_urdf.h"
#include "snake_ddqn/sim/colours.h"

namespace snake_ddqn
{
namespace
{
constexpr int kCircleSegments = 72;
constexpr double kLineWidth = 0.02;   ///< [m]
constexpr double kGoalDiameter = 0.15;  ///< [m]

double wallNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std_msgs::ColorRGBA color(float r, float g, float b, float a = 1.0f)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

/// A material colour of the scene (colours.h), as the camera renders it.
std_msgs::ColorRGBA color(const Colour& colour, float a = 1.0f)
{
  return color(static_cast<float>(colour.r), static_cast<float>(colour.g), static_cast<float>(colour.b), a);
}

geometry_msgs::Point point(double x, double y, double z)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker baseMarker(const std::string& frame, const std::string& ns, int id, int type,
                                      const ros::Time& stamp)
{
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}
}  // namespace

SnakeDisplay::SnakeDisplay(ros::NodeHandle& nh, const CommonNodeParams& params)
  : task_config_(params.task)
  , body_(params.snake.body)
  , world_frame_(params.world_frame)
  , base_frame_(params.base_frame)
  , scan_frame_(scanFrame(params.base_frame))
  , clock_(params.publish_clock)
  , throttle_(params.publish_rate)
  , pacer_(params.real_time_factor)
  , last_goal_x_(std::numeric_limits<double>::quiet_NaN())
  , last_goal_y_(std::numeric_limits<double>::quiet_NaN())
  , optical_frame_(cameraOpticalFrame(params.base_frame))
  , image_transport_(nh)
{
  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("snake/pose", 10);
  beta_pub_ = nh.advertise<std_msgs::Float64>("snake/beta", 10);
  state_pub_ = nh.advertise<snake_ddqn::SnakeState>("snake/state", 10);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  for (int joint = 0; joint < params.snake.jointCount(); ++joint)
    joint_names_.push_back(jointName(joint));
  goal_pub_ = nh.advertise<geometry_msgs::PointStamped>("snake/goal", 1, /*latch=*/true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("snake/markers", 2);
  scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("snake/scan", 10);
  if (params.camera.enabled)
  {
    camera_pub_ = image_transport_.advertiseCamera("snake/camera/image_raw", 2);
    depth_pub_ = image_transport_.advertise("snake/camera/depth/image_raw", 2);
  }
}

void SnakeDisplay::attach(SnakeTask& task)
{
  const SnakeTask* observed = &task;
  task.setPhysicsStepObserver([this, observed](const SnakeWorld& world) { onPhysicsStep(*observed, world); });
  task.setCameraFrameObserver([this, observed](const CameraFrame& frame) { publishFrame(*observed, frame); });
}

void SnakeDisplay::detach(SnakeTask& task)
{
  task.setPhysicsStepObserver({});
  task.setCameraFrameObserver({});
}

void SnakeDisplay::onPhysicsStep(const SnakeTask& task, const SnakeWorld& world)
{
  const double sim_time = world.time();
  // A clock that went back means a reset: that step advanced from 0.
  const double sim_dt = sim_time >= last_sim_time_ ? sim_time - last_sim_time_ : sim_time;
  last_sim_time_ = sim_time;
  clock_.advance(sim_dt);
  const double wait_s = pacer_.advance(sim_dt, wallNow());
  if (wait_s > 0.0)
    std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));

  if (task.goalX() != last_goal_x_ || task.goalY() != last_goal_y_)
    throttle_.force();
  if (throttle_.ready(wallNow()))
    publish(task, world);
}

void SnakeDisplay::publishFrame(const SnakeTask& task, const CameraFrame& frame)
{
  if (!camera_pub_ || throttle_.rateHz() <= 0.0)
    return;
  if (camera_pub_.getNumSubscribers() == 0 && depth_pub_.getNumSubscribers() == 0)
    return;
  const ros::Time stamp = clock_.stamp();  // the frame is of the world now
  camera_pub_.publish(colourImageMessage(frame, optical_frame_, stamp),
                      cameraInfoMessage(*task.camera(), optical_frame_, stamp));
  depth_pub_.publish(depthImageMessage(frame, optical_frame_, stamp));
}

void SnakeDisplay::publishNow(const SnakeTask& task)
{
  if (throttle_.rateHz() <= 0.0)
    return;
  throttle_.force();
  throttle_.ready(wallNow());
  publish(task, task.simulator().world());
}

void SnakeDisplay::publish(const SnakeTask& task, const SnakeWorld& world)
{
  const ros::Time stamp = clock_.stamp();
  const double x = world.headX();
  const double y = world.headY();
  const double yaw = world.headYaw();
  const std::vector<LinkPose> links = world.linkPoses();
  const double z = links.empty() ? 0.0 : links.front().z;

  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = world_frame_;
  pose.header.stamp = stamp;
  pose.pose.position = point(x, y, z);
  pose.pose.orientation.z = std::sin(0.5 * yaw);
  pose.pose.orientation.w = std::cos(0.5 * yaw);
  pose_pub_.publish(pose);

  // The head link's full pose, so that the links robot_state_publisher hangs off it sit on the body.
  if (!links.empty())
  {
    const LinkPose& head = links.front();
    geometry_msgs::TransformStamped transform;
    transform.header = pose.header;
    transform.child_frame_id = base_frame_;
    transform.transform.translation.x = head.x;
    transform.transform.translation.y = head.y;
    transform.transform.translation.z = head.z;
    transform.transform.rotation.x = head.qx;
    transform.transform.rotation.y = head.qy;
    transform.transform.rotation.z = head.qz;
    transform.transform.rotation.w = head.qw;
    tf_broadcaster_.sendTransform(transform);
  }

  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = joint_names_;
  joints.position = world.jointAngles();
  joint_pub_.publish(joints);

  const double beta_deg = computeBeta(x, y, yaw, task.goalX(), task.goalY());
  std_msgs::Float64 beta;
  beta.data = beta_deg;
  beta_pub_.publish(beta);

  snake_ddqn::SnakeState state;
  state.header = pose.header;
  state.beta = beta_deg * M_PI / 180.0;
  state.head_yaw = yaw;
  state.goal = point(task.goalX(), task.goalY(), 0.0);
  state.distance_to_goal = task.distanceToGoal();
  state.state_bin = static_cast<uint8_t>(betaToBin(beta_deg));
  state.last_action = static_cast<uint8_t>(task.simulator().gaitGenerator().currentGait());
  state_pub_.publish(state);

  if (task.goalX() != last_goal_x_ || task.goalY() != last_goal_y_)
  {
    geometry_msgs::PointStamped goal;
    goal.header = pose.header;
    goal.point = point(task.goalX(), task.goalY(), 0.0);
    goal_pub_.publish(goal);
    last_goal_x_ = task.goalX();
    last_goal_y_ = task.goalY();
  }

  if (markers_pub_.getNumSubscribers() > 0)
    markers_pub_.publish(makeMarkers(world, task.goalX(), task.goalY(), stamp));
  if (task.usesRangeSensor())
    publishScan(task, world, stamp);
}

sensor_msgs::LaserScan laserScanMessage(const RangeSensorConfig& sensor, const std::vector<double>& ranges,
                                        const std::string& frame, const ros::Time& stamp)
{
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = frame;
  scan.header.stamp = stamp;
  const double fov = sensor.field_of_view * M_PI / 180.0;
  scan.angle_min = static_cast<float>(-0.5 * fov);
  scan.angle_max = static_cast<float>(0.5 * fov);
  scan.angle_increment = static_cast<float>(fov / (sensor.rays - 1));
  scan.range_min = 0.0f;
  scan.range_max = static_cast<float>(sensor.range_max);
  for (double range : ranges)
    scan.ranges.push_back(static_cast<float>(range));  // +Inf: nothing within range_max (REP 117)
  return scan;
}

geometry_msgs::TransformStamped scanTransform(const SnakeWorld& world, const SnakeBodyConfig& body,
                                              const std::string& world_frame, const std::string& scan_frame,
                                              const ros::Time& stamp)
{
  const double yaw = world.headYaw();
  const double nose = body.rangeSensorOffset();
  geometry_msgs::TransformStamped transform;
  transform.header.frame_id = world_frame;
  transform.header.stamp = stamp;
  transform.child_frame_id = scan_frame;
  transform.transform.translation.x = world.headX() + nose * std::cos(yaw);
  transform.transform.translation.y = world.headY() + nose * std::sin(yaw);
  transform.transform.translation.z = 0.5 * body.link_height;
  transform.transform.rotation.z = std::sin(0.5 * yaw);
  transform.transform.rotation.w = std::cos(0.5 * yaw);
  return transform;
}

void SnakeDisplay::publishScan(const SnakeTask& task, const SnakeWorld& world, const ros::Time& stamp)
{
  tf_broadcaster_.sendTransform(scanTransform(world, body_, world_frame_, scan_frame_, stamp));
  if (scan_pub_.getNumSubscribers() == 0)
    return;
  const RangeSensorConfig& sensor = task.config().range_sensor;
  scan_pub_.publish(laserScanMessage(sensor, world.rangeScan(sensor), scan_frame_, stamp));
}

visualization_msgs::MarkerArray SnakeDisplay::makeMarkers(const SnakeWorld& world, double goal_x, double goal_y,
                                                          const ros::Time& stamp) const
{
  visualization_msgs::MarkerArray array;
  const std::vector<LinkPose> links = world.linkPoses();
  for (std::size_t i = 0; i < links.size(); ++i)
  {
    auto m = baseMarker(world_frame_, "links", static_cast<int>(i), visualization_msgs::Marker::CUBE, stamp);
    const LinkPose& l = links[i];
    m.pose.position = point(l.x, l.y, l.z);
    m.pose.orientation.x = l.qx;
    m.pose.orientation.y = l.qy;
    m.pose.orientation.z = l.qz;
    m.pose.orientation.w = l.qw;
    m.scale.x = body_.link_length;
    m.scale.y = body_.link_width;
    m.scale.z = body_.link_height;
    m.color = i == 0 ? color(kHeadColour) : color(kBodyColour);
    array.markers.push_back(m);
  }

  const std::vector<Obstacle>& obstacles = world.obstacles();
  const std::vector<ObstaclePose> poses = world.obstaclePoses();
  for (std::size_t i = 0; i < obstacles.size(); ++i)
  {
    const Obstacle& o = obstacles[i];
    const bool box = o.shape == ObstacleShape::BOX;
    auto m = baseMarker(world_frame_, "obstacles", static_cast<int>(i),
                        box ? visualization_msgs::Marker::CUBE : visualization_msgs::Marker::CYLINDER, stamp);
    m.pose.position = point(poses[i].x, poses[i].y, 0.5 * o.height);
    m.pose.orientation.z = std::sin(0.5 * poses[i].yaw);
    m.pose.orientation.w = std::cos(0.5 * poses[i].yaw);
    m.scale.x = box ? o.length : 2.0 * o.radius;
    m.scale.y = box ? o.width : 2.0 * o.radius;
    m.scale.z = o.height;
    m.color = o.motion == ObstacleMotion::STATIC ? color(kStaticObstacleColour) : color(kMovingObstacleColour);
    array.markers.push_back(m);
  }
  // The obstacles of an earlier episode that this one does not have.
  for (std::size_t i = obstacles.size(); i < obstacle_markers_; ++i)
  {
    auto m = baseMarker(world_frame_, "obstacles", static_cast<int>(i), visualization_msgs::Marker::CUBE, stamp);
    m.action = visualization_msgs::Marker::DELETE;
    array.markers.push_back(m);
  }
  obstacle_markers_ = obstacles.size();

  auto goal = baseMarker(world_frame_, "goal", 0, visualization_msgs::Marker::SPHERE, stamp);
  goal.pose.position = point(goal_x, goal_y, 0.5 * kGoalDiameter);
  goal.scale.x = goal.scale.y = goal.scale.z = kGoalDiameter;
  goal.color = color(kGoalColour);
  array.markers.push_back(goal);

  auto circle = baseMarker(world_frame_, "goal_circle", 0, visualization_msgs::Marker::LINE_STRIP, stamp);
  circle.scale.x = kLineWidth;
  circle.color = color(kGoalColour, 0.8f);
  for (int k = 0; k <= kCircleSegments; ++k)
  {
    const double angle = 2.0 * M_PI * k / kCircleSegments;
    circle.points.push_back(point(goal_x + task_config_.goal_radius * std::cos(angle),
                                  goal_y + task_config_.goal_radius * std::sin(angle), 0.01));
  }
  array.markers.push_back(circle);

  auto arena = baseMarker(world_frame_, "arena", 0, visualization_msgs::Marker::LINE_STRIP, stamp);
  arena.scale.x = kLineWidth;
  arena.color = color(0.6f, 0.6f, 0.6f);
  const double hx = 0.5 * task_config_.arena_length;
  const double hy = 0.5 * task_config_.arena_width;
  const double corners[][2] = { { -hx, -hy }, { hx, -hy }, { hx, hy }, { -hx, hy }, { -hx, -hy } };
  for (const auto& corner : corners)
    arena.points.push_back(point(corner[0], corner[1], 0.0));
  array.markers.push_back(arena);
  return array;
}

}  // namespace snake_ddqn
