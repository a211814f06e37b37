// The navigator's map and plan as nav_msgs: the cell values (-1 unknown, the occupancy probability in
// percent from the log-odds), the grid's geometry and row order, the frame and stamps, the plan's poses.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "snake_ddqn/ros/navigation_messages.h"

namespace snake_ddqn
{
namespace
{
TEST(NavigationMessages, CellValuesAreTheOccupancyProbabilityInPercentAndMinusOneUnseen)
{
  EXPECT_EQ(occupancyPercent(0.0), -1);
  // 100 / (1 + exp(-l)), rounded.
  EXPECT_EQ(occupancyPercent(0.85), 70);   // one hit: 70.06
  EXPECT_EQ(occupancyPercent(-0.4), 40);   // one miss: 40.13
  EXPECT_EQ(occupancyPercent(2.0), 88);    // the clamp's top: 88.08
  EXPECT_EQ(occupancyPercent(-1.0), 27);   // its bottom: 26.89
  EXPECT_EQ(occupancyPercent(0.05), 51);   // 51.25: known, barely
  EXPECT_EQ(occupancyPercent(40.0), 100);
  EXPECT_EQ(occupancyPercent(-40.0), 0);
}

TEST(NavigationMessages, TheGridKeepsItsGeometryRowOrderFrameAndStamp)
{
  MappingConfig mapping;
  mapping.resolution = 0.1;
  mapping.origin_x = -1.0;
  mapping.origin_y = -0.5;
  mapping.length = 0.4;  // 4 columns
  mapping.width = 0.3;   // 3 rows
  OccupancyGrid grid(mapping, RangeSensorConfig{}, 0.0);
  ASSERT_EQ(grid.columns(), 4);
  ASSERT_EQ(grid.rows(), 3);
  // The top row first, as on the page: row 2 is "#..?", row 0 (the lower edge) "?..#".
  grid.reset(priorFromRows({ "#..?", "????", "?..#" }));
  const nav_msgs::OccupancyGrid msg = occupancyGridMessage(grid, "odom", ros::Time(12.5));
  EXPECT_EQ(msg.header.frame_id, "odom");
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  EXPECT_FLOAT_EQ(msg.info.resolution, 0.1f);
  EXPECT_EQ(msg.info.width, 4u);
  EXPECT_EQ(msg.info.height, 3u);
  EXPECT_DOUBLE_EQ(msg.info.origin.position.x, -1.0);
  EXPECT_DOUBLE_EQ(msg.info.origin.position.y, -0.5);
  EXPECT_DOUBLE_EQ(msg.info.origin.orientation.w, 1.0);
  EXPECT_DOUBLE_EQ(msg.info.origin.orientation.z, 0.0);
  // Row-major from the lower-left corner: occupied at max_log_odds 2.0 (88), free at min_log_odds -1.0 (27).
  const std::vector<signed char> expected = { -1, 27, 27, 88,  -1, -1, -1, -1,  88, 27, 27, -1 };
  ASSERT_EQ(msg.data.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(static_cast<int>(msg.data[i]), static_cast<int>(expected[i])) << "cell " << i;
  // The cell of world point (-0.65, -0.45) is column 3, row 0: occupied.
  const auto cell = grid.cellAt(-0.65, -0.45);
  ASSERT_TRUE(cell);
  EXPECT_EQ(msg.data[static_cast<std::size_t>(cell->row * 4 + cell->column)], 88);
}

TEST(NavigationMessages, ThePathHasThePlansPosesAndHeadingsElseTheGridPathsElseNone)
{
  Plan plan;
  plan.status = PlanStatus::FOUND;
  plan.poses = { PathPose{ 0.0, 0.0, 0.0 }, PathPose{ 0.05, 0.0, 0.0 }, PathPose{ 0.1, 0.02, M_PI / 2 } };
  const nav_msgs::Path msg = pathMessage(plan, "odom", ros::Time(3.0));
  EXPECT_EQ(msg.header.frame_id, "odom");
  EXPECT_EQ(msg.header.stamp, ros::Time(3.0));
  ASSERT_EQ(msg.poses.size(), 3u);
  for (const auto& pose : msg.poses)
  {
    EXPECT_EQ(pose.header.frame_id, "odom");
    EXPECT_EQ(pose.header.stamp, ros::Time(3.0));
  }
  EXPECT_DOUBLE_EQ(msg.poses[1].pose.position.x, 0.05);
  EXPECT_DOUBLE_EQ(msg.poses[2].pose.position.y, 0.02);
  EXPECT_DOUBLE_EQ(msg.poses[0].pose.orientation.w, 1.0);
  EXPECT_NEAR(msg.poses[2].pose.orientation.z, std::sqrt(0.5), 1e-15);  // a quarter turn: sin(pi / 4)
  EXPECT_NEAR(msg.poses[2].pose.orientation.w, std::sqrt(0.5), 1e-15);

  // No plan the turning circle allows: the grid path the local goal follows instead.
  plan.status = PlanStatus::NO_PATH;
  plan.poses.clear();
  plan.grid_path = { PathPose{ 1.0, 1.0, M_PI }, PathPose{ 0.95, 1.0, M_PI } };
  const nav_msgs::Path grid_path = pathMessage(plan, "odom", ros::Time(4.0));
  ASSERT_EQ(grid_path.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(grid_path.poses[1].pose.position.x, 0.95);
  EXPECT_NEAR(grid_path.poses[1].pose.orientation.z, 1.0, 1e-15);  // a half turn: sin(pi / 2)

  plan.grid_path.clear();
  const nav_msgs::Path none = pathMessage(plan, "odom", ros::Time(4.0));
  EXPECT_TRUE(none.poses.empty());
  EXPECT_EQ(none.header.frame_id, "odom");
  EXPECT_EQ(none.header.stamp, ros::Time(4.0));
}

}  // namespace
}  // namespace snake_ddqn
