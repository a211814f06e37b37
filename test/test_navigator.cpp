// The navigator on hand-made scans: the local goal on the plan, no search while nothing changed, a search when a
// wall appears or the head leaves the plan, the goal itself without a plan (counted), and a recovery towards
// the roomier side after actions without progress.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "snake_ddqn/rl/navigation/navigator.h"

namespace snake_ddqn
{
namespace
{
constexpr double kNothing = std::numeric_limits<double>::infinity();

/// The default sensor: 121 rays over 360 deg, ray i at bearing -180 + 3 i deg; nothing within 2 m.
std::vector<double> emptyScan()
{
  return std::vector<double>(static_cast<std::size_t>(RangeSensorConfig().rays), kNothing);
}

/// The default config on the default 8 x 6 m grid; the sensor at the head's centre.
Navigator navigator()
{
  return Navigator(NavigationConfig(), RangeSensorConfig(), 0.0);
}

TEST(Navigator, TheLocalGoalIsTheLookaheadPointAndNothingIsSearchedAgainWhileNothingChanges)
{
  Navigator nav = navigator();
  const HeadPose head{ 0.0, 0.0, 0.0 };
  nav.reset(head, emptyScan(), PlanePoint{ 2.5, 0.0 });
  ASSERT_TRUE(nav.plan().found());
  // Straight ahead on an empty map: 1.0 m (lookahead) along the plan from the head.
  EXPECT_NEAR(nav.localGoal().x, 1.0, 1e-9);
  EXPECT_NEAR(nav.localGoal().y, 0.0, 1e-9);
  for (int action = 1; action <= 9; ++action)
    nav.update(head, emptyScan());
  EXPECT_EQ(nav.counts().plans, 1);  // the map's occupied cells and the head's place unchanged
  EXPECT_EQ(nav.counts().fallback_actions, 0);
  EXPECT_EQ(nav.counts().recoveries, 0);
  EXPECT_FALSE(nav.recovering());
}

TEST(Navigator, AWallThatAppearsOrAHeadOffThePlanIsSearchedAgain)
{
  Navigator nav = navigator();
  nav.reset(HeadPose{ 0.0, 0.0, 0.0 }, emptyScan(), PlanePoint{ 2.5, 0.0 });
  ASSERT_EQ(nav.counts().plans, 1);
  // The rays within +-9 deg of the heading (rays 57-63) end 1.0 m ahead: a wall across the line.
  std::vector<double> wall = emptyScan();
  for (std::size_t i = 57; i <= 63; ++i)
    wall[i] = 1.0;
  // Its cells were seen free at the start (-0.4): one hit leaves them unknown (0.45), nothing to plan round...
  nav.update(HeadPose{ 0.0, 0.0, 0.0 }, wall);
  EXPECT_EQ(nav.counts().plans, 1);
  // ... the second makes them occupied (1.3 >= 0.5): searched again.
  nav.update(HeadPose{ 0.0, 0.0, 0.0 }, wall);
  EXPECT_EQ(nav.counts().plans, 2);
  ASSERT_TRUE(nav.plan().found());
  EXPECT_GT(std::abs(nav.localGoal().y), 0.05);  // round the wall, off the line
  nav.update(HeadPose{ 0.0, 0.0, 0.0 }, wall);  // the same cells occupied still: no search
  EXPECT_EQ(nav.counts().plans, 2);
  // 0.4 m to the side of a plan that starts at the origin: more than replan_distance (0.3 m) off it.
  nav.update(HeadPose{ 0.0, -0.4 * (nav.localGoal().y > 0 ? 1 : -1), 0.0 }, wall);
  EXPECT_EQ(nav.counts().plans, 3);
}

TEST(Navigator, WithoutAPlanTheGoalItselfIsTheLocalGoalAndCounted)
{
  Navigator nav = navigator();
  // A goal off the grid ([-4, 4] x [-3, 3] m): no plan (proved), the episode goes on towards the goal.
  const PlanePoint goal{ 10.0, 0.0 };
  nav.reset(HeadPose{ 0.0, 0.0, 0.0 }, emptyScan(), goal);
  EXPECT_EQ(nav.plan().status, PlanStatus::NO_PATH);
  EXPECT_EQ(nav.localGoal().x, goal.x);
  EXPECT_EQ(nav.localGoal().y, goal.y);
  EXPECT_EQ(nav.counts().fallback_actions, 1);
  nav.update(HeadPose{ 0.2, 0.0, 0.0 }, emptyScan());  // 0.2 m from where it searched: not searched again
  EXPECT_EQ(nav.counts().plans, 1);
  EXPECT_EQ(nav.counts().fallback_actions, 2);
  nav.update(HeadPose{ 0.4, 0.0, 0.0 }, emptyScan());  // 0.4 m: searched again, still no plan
  EXPECT_EQ(nav.counts().plans, 2);
  EXPECT_EQ(nav.counts().fallback_actions, 3);
  EXPECT_EQ(nav.counts().grid_path_actions, 0);  // nor a grid path: the goal is off the map
}

/// The range of the ray from (0, 0) at `bearing` [rad] to the nearest of the walls of a U around the head,
/// open behind it: arms along y = +-0.7 m from x = -0.3 to 0.8 m, its bottom along x = 0.8 m; +infinity
/// beyond the sensor's 2 m.
double rangeInU(double bearing)
{
  const double c = std::cos(bearing), s = std::sin(bearing);
  double range = kNothing;
  if (c > 0.0 && std::abs(0.8 / c * s) <= 0.7)
    range = std::min(range, 0.8 / c);  // the bottom
  if (s != 0.0)
  {
    const double t = 0.7 / std::abs(s), x = t * c;  // an arm
    if (x >= -0.3 && x <= 0.8)
      range = std::min(range, t);
  }
  return range <= RangeSensorConfig().range_max ? range : kNothing;
}

// Deep in a dead end (its open band, about 1.0 m between the grown arms, narrower than the 1.5 m turning
// circle), facing its bottom, the goal beyond it: no plan turns round, so the local goal is the grid path's
// lookahead point, behind the head towards the mouth, not the goal through the bottom; counted.
TEST(Navigator, InADeadEndWithoutAPlanTheGridPathLeadsOut)
{
  Navigator nav = navigator();
  const RangeSensorConfig sensor;
  std::vector<double> scan(static_cast<std::size_t>(sensor.rays));
  for (int i = 0; i < sensor.rays; ++i)
    scan[static_cast<std::size_t>(i)] = rangeInU((-sensor.field_of_view / 2 + i * sensor.field_of_view /
                                                  (sensor.rays - 1)) * M_PI / 180.0);
  nav.reset(HeadPose{ 0.0, 0.0, 0.0 }, scan, PlanePoint{ 3.0, 0.0 });
  ASSERT_FALSE(nav.plan().found()) << planStatusName(nav.plan().status);
  ASSERT_FALSE(nav.plan().grid_path.empty());
  EXPECT_LT(nav.localGoal().x, 0.0);  // behind the head: out through the mouth
  EXPECT_EQ(nav.counts().grid_path_actions, 1);
  EXPECT_EQ(nav.counts().fallback_actions, 0);
}

TEST(Navigator, NoProgressForTenActionsTurnsAwayToTheRoomierSideForThreeThenSearchesAgain)
{
  Navigator nav = navigator();
  const HeadPose head{ 0.0, 0.0, 0.0 };
  nav.reset(head, emptyScan(), PlanePoint{ 2.5, 0.0 });
  for (int action = 1; action <= 9; ++action)
    nav.update(head, emptyScan());
  EXPECT_EQ(nav.counts().recoveries, 0);
  nav.update(head, emptyScan());  // the tenth action without the way left shrinking by 0.1 m
  EXPECT_EQ(nav.counts().recoveries, 1);
  EXPECT_TRUE(nav.recovering());
  // Both halves of the scan see nothing: the left, 1.0 m (lookahead) square to the heading.
  EXPECT_NEAR(nav.localGoal().x, 0.0, 1e-12);
  EXPECT_NEAR(nav.localGoal().y, 1.0, 1e-12);
  nav.update(head, emptyScan());
  nav.update(head, emptyScan());
  EXPECT_TRUE(nav.recovering());  // three actions: the one that started it and two more
  EXPECT_EQ(nav.counts().plans, 1);
  nav.update(head, emptyScan());
  EXPECT_FALSE(nav.recovering());
  EXPECT_EQ(nav.counts().plans, 2);  // searched again after the recovery
  EXPECT_NEAR(nav.localGoal().x, 1.0, 1e-9);

  // Posts 0.5 m away on the left half of the fan (bearings 3-177 deg): the recovery turns right.
  Navigator right = navigator();
  std::vector<double> left_crowded = emptyScan();
  for (std::size_t i = 61; i < 120; ++i)
    left_crowded[i] = 0.5;
  right.reset(head, left_crowded, PlanePoint{ 2.5, 0.0 });
  for (int action = 1; action <= 10; ++action)
    right.update(head, left_crowded);
  EXPECT_EQ(right.counts().recoveries, 1);
  EXPECT_NEAR(right.localGoal().x, 0.0, 1e-12);
  EXPECT_NEAR(right.localGoal().y, -1.0, 1e-12);
}

// A head 0.05 m an action along the plan (slower than min_progress, 0.1 m, as on mud) beside a wall whose far
// end the scan keeps finding: the occupied cells change and the plan is searched at every action, and each
// search takes the best way left afresh, so no action is progress and the tenth starts a recovery. The rule
// the navigation results were measured with (docs/navigation.md says why it stays).
TEST(Navigator, WithASearchAtEveryActionProgressIsOneActionsAndSlowHeadsRecoverPeriodically)
{
  Navigator nav = navigator();
  const RangeSensorConfig sensor;
  // The rays at bearings 30-150 deg end on the line y = 0.8 m, parallel to the heading; the others see nothing.
  std::vector<double> wall_on_the_left = emptyScan();
  for (int i = 0; i < sensor.rays; ++i)
  {
    const double bearing = (-180.0 + 3.0 * i) * M_PI / 180.0;
    if (bearing >= M_PI / 6 - 1e-9 && bearing <= 5 * M_PI / 6 + 1e-9)
      wall_on_the_left[static_cast<std::size_t>(i)] = 0.8 / std::sin(bearing);
  }
  nav.reset(HeadPose{ 0.0, 0.0, 0.0 }, wall_on_the_left, PlanePoint{ 2.5, 0.0 });
  ASSERT_TRUE(nav.plan().found());
  for (int action = 1; action <= 9; ++action)
    nav.update(HeadPose{ 0.05 * action, 0.0, 0.0 }, wall_on_the_left);
  EXPECT_EQ(nav.counts().plans, 10);  // the reset's and one an action: the wall's front end moved into new cells
  EXPECT_EQ(nav.counts().recoveries, 0);
  nav.update(HeadPose{ 0.5, 0.0, 0.0 }, wall_on_the_left);  // 0.5 m along, but never 0.1 m within a search
  EXPECT_EQ(nav.counts().recoveries, 1);
  EXPECT_TRUE(nav.recovering());
}

TEST(Navigator, TheSameScansPosesAndGoalGiveTheSameLocalGoals)
{
  Navigator a = navigator(), b = navigator();
  std::vector<double> wall = emptyScan();
  for (std::size_t i = 55; i <= 65; ++i)
    wall[i] = 0.8;
  a.reset(HeadPose{ -1.0, 0.2, 0.1 }, wall, PlanePoint{ 2.0, 0.0 });
  b.reset(HeadPose{ -1.0, 0.2, 0.1 }, wall, PlanePoint{ 2.0, 0.0 });
  for (int action = 0; action < 15; ++action)
  {
    const HeadPose head{ -1.0 + 0.05 * action, 0.2, 0.1 + 0.02 * action };
    a.update(head, wall);
    b.update(head, wall);
    EXPECT_EQ(a.localGoal().x, b.localGoal().x);
    EXPECT_EQ(a.localGoal().y, b.localGoal().y);
  }
  EXPECT_EQ(a.counts().plans, b.counts().plans);
  EXPECT_EQ(a.counts().recoveries, b.counts().recoveries);
}

}  // namespace
}  // namespace snake_ddqn
