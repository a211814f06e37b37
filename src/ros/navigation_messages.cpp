// The navigator's map and plan as nav_msgs.
#include "snake_ddqn/ros/navigation_messages.h"

#include <cmath>

namespace snake_ddqn
{
signed char occupancyPercent(double log_odds)
{
  if (log_odds == 0.0)
    return -1;
  const double percent = 100.0 / (1.0 + std::exp(-log_odds));
  return static_cast<signed char>(std::lround(percent));
}

nav_msgs::OccupancyGrid occupancyGridMessage(const OccupancyGrid& grid, const std::string& frame,
                                             const ros::Time& stamp)
{
  const MappingConfig& config = grid.config();
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(config.resolution);
  msg.info.width = static_cast<std::uint32_t>(grid.columns());
  msg.info.height = static_cast<std::uint32_t>(grid.rows());
  msg.info.origin.position.x = config.origin_x;
  msg.info.origin.position.y = config.origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(static_cast<std::size_t>(grid.columns()) * static_cast<std::size_t>(grid.rows()));
  std::size_t i = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
      msg.data[i++] = occupancyPercent(grid.logOdds(GridCell{ column, row }));
  return msg;
}

nav_msgs::Path pathMessage(const Plan& plan, const std::string& frame, const ros::Time& stamp)
{
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  const std::vector<PathPose>& way = plan.found() ? plan.poses : plan.grid_path;
  msg.poses.reserve(way.size());
  for (const PathPose& p : way)
  {
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose.position.x = p.x;
    pose.pose.position.y = p.y;
    pose.pose.orientation.z = std::sin(0.5 * p.yaw);
    pose.pose.orientation.w = std::cos(0.5 * p.yaw);
    msg.poses.push_back(pose);
  }
  return msg;
}

NavigationPublisher::NavigationPublisher(ros::NodeHandle& nh, const std::string& frame) : frame_(frame)
{
  map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("snake/map", 1, /*latch=*/true);
  plan_pub_ = nh.advertise<nav_msgs::Path>("snake/plan", 1, /*latch=*/true);
}

void NavigationPublisher::publish(const Navigator& navigator, const ros::Time& stamp)
{
  publish(occupancyGridMessage(navigator.grid(), frame_, stamp), pathMessage(navigator.plan(), frame_, stamp));
}

void NavigationPublisher::publish(const nav_msgs::OccupancyGrid& map, const nav_msgs::Path& plan)
{
  map_pub_.publish(map);
  plan_pub_.publish(plan);
}

}  // namespace snake_ddqn
