// The navigator's map and plan as ROS messages (nav_msgs/OccupancyGrid on snake/map, nav_msgs/Path on
// snake/plan), the one conversion that evaluate_node and snake_controller both publish with.
#ifndef SNAKE_DDQN_ROS_NAVIGATION_MESSAGES_H
#define SNAKE_DDQN_ROS_NAVIGATION_MESSAGES_H

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <string>

#include "snake_ddqn/rl/navigation/global_planner.h"
#include "snake_ddqn/rl/navigation/navigator.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"

namespace snake_ddqn
{
/// A cell's value in nav_msgs/OccupancyGrid from its log-odds l: -1 (unknown) where l is 0 (never seen, or the
/// readings cancelled out), else the occupancy probability 1 / (1 + exp(-l)) in percent, rounded, in 0..100.
signed char occupancyPercent(double log_odds);

/// `grid` in `frame` [m], stamped `stamp`: info.resolution, width (columns), height (rows) and origin (the
/// lower-left corner, unrotated) as the grid's, data row-major from that corner (occupancyPercent per cell).
nav_msgs::OccupancyGrid occupancyGridMessage(const OccupancyGrid& grid, const std::string& frame,
                                             const ros::Time& stamp);

/// The way the local goal follows, from the head to the goal, in `frame`, each pose stamped `stamp` (x, y [m],
/// heading as a yaw-only orientation): `plan`'s poses when it was FOUND, else its grid path (none when it has
/// none either).
nav_msgs::Path pathMessage(const Plan& plan, const std::string& frame, const ros::Time& stamp);

/// Advertises snake/map and snake/plan (relative to `nh`, latched, so that a viewer started later sees the
/// last ones) and publishes a navigator's map and plan.
class NavigationPublisher
{
public:
  NavigationPublisher(ros::NodeHandle& nh, const std::string& frame);
  /// The map and the plan of `navigator` now, stamped `stamp`.
  void publish(const Navigator& navigator, const ros::Time& stamp);
  /// Messages made already (occupancyGridMessage, pathMessage), e.g. under a lock that guards the navigator.
  void publish(const nav_msgs::OccupancyGrid& map, const nav_msgs::Path& plan);

private:
  std::string frame_;
  ros::Publisher map_pub_;
  ros::Publisher plan_pub_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_NAVIGATION_MESSAGES_H
