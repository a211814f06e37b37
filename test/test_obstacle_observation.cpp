// The obstacle task's state (a hand-made scan and beta, encoded as obstacle_observation.h's worked example)
// and the reactive avoider's choice of bearing on hand-made readings.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "snake_ddqn/rl/obstacles/avoider_policy.h"
#include "snake_ddqn/rl/obstacles/obstacle_observation.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
namespace
{
constexpr double kNone = std::numeric_limits<double>::infinity();

/// 121 rays all around, 3 degrees apart, 2 m range (the shipped sensor); ray 60 straight ahead.
RangeReading emptyReading()
{
  RangeReading reading;
  reading.ranges.assign(121, kNone);
  return reading;
}

/// What the avoider reads: beta [deg], the goal's distance [m] and the scan.
EnvironmentInfo avoiderInfo(double beta_deg, double goal_distance, std::optional<RangeReading> ranges)
{
  EnvironmentInfo info;
  info.sim_time = 0.0;
  info.beta_deg = beta_deg;
  info.goal_distance = goal_distance;
  info.ranges = std::move(ranges);
  return info;
}

TEST(ObstacleObservation, TheWorkedExample)
{
  const RangeSensorConfig sensor;
  std::vector<double> now(121, kNone), before(121, kNone);
  now[60] = 0.5;
  before[60] = 0.7;
  const std::vector<int> nearness = nearnessByBearing(now, sensor);
  const std::vector<int> previous = nearnessByBearing(before, sensor);
  EXPECT_EQ(nearness[60], 15);
  EXPECT_EQ(previous[60], 13);
  for (int c = 0; c < 121; ++c)
  {
    if (c != 60)
    {
      EXPECT_EQ(nearness[static_cast<std::size_t>(c)], 0) << c;
    }
  }

  const int beta_bin = betaToBin(-6.5);
  ASSERT_EQ(beta_bin, 57);
  const Observation observation = obstacleObservation(beta_bin, nearness, previous);
  ASSERT_EQ(observation.size(), 243);
  EXPECT_EQ(observation[0], 57);
  EXPECT_EQ(observation[1 + 60], 15);
  EXPECT_EQ(observation[1 + 121 + 60], 13);

  const ObstacleScanEncoder encoder;
  ASSERT_TRUE(encoder.valid(observation));
  const std::vector<float> input = encoder.input(observation);
  ASSERT_EQ(input.size(), 6u * 121u);
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_FLOAT_EQ(input[r * 121 + 57], 1.0f) << "row " << r;
    EXPECT_FLOAT_EQ(input[r * 121 + 56], 0.75f);
    EXPECT_FLOAT_EQ(input[r * 121 + 59], 0.5f);
    EXPECT_FLOAT_EQ(input[r * 121 + 60], 0.0f);
  }
  EXPECT_FLOAT_EQ(input[3 * 121 + 60], 0.75f);
  EXPECT_FLOAT_EQ(input[4 * 121 + 60], 0.75f);
  EXPECT_FLOAT_EQ(input[5 * 121 + 60], 0.65f);
  EXPECT_FLOAT_EQ(input[3 * 121 + 57], 0.0f);
  EXPECT_EQ(encoder.name(), "obstacles");
  EXPECT_EQ(encoder.rowReplicatedCodes(), 0);  // rows differ: the agent's general path
}

TEST(ObstacleObservation, RaysFallIntoTheBetaBinsOfTheirBearings)
{
  // 5 rays over 60 degrees: bearings -30, -15, 0, 15, 30, in bins 50, 55, 60, 65, 70 (Eq. 10).
  RangeSensorConfig sensor;
  sensor.rays = 5;
  sensor.field_of_view = 60.0;
  sensor.range_max = 1.0;
  const std::vector<int> nearness = nearnessByBearing({ 0.0, 0.25, kNone, 1.0, 0.9 }, sensor);
  EXPECT_EQ(nearness[50], 20);  // touching
  EXPECT_EQ(nearness[55], 15);
  EXPECT_EQ(nearness[60], 0);   // no hit
  EXPECT_EQ(nearness[65], 0);   // at range_max: nothing within range
  EXPECT_EQ(nearness[70], 2);
  int nonzero = 0;
  for (int level : nearness)
    nonzero += level != 0;
  EXPECT_EQ(nonzero, 3);
  EXPECT_THROW(nearnessByBearing({ 1.0 }, sensor), std::invalid_argument);
}

TEST(ReactiveAvoider, SteersTowardsTheFreeBearingNearestTheGoal)
{
  ReactiveAvoiderPolicy avoider;  // 15 deg dead band, 0.6 m clearance, +-12 deg of free rays
  RangeReading reading = emptyReading();
  // Nothing in the way: the goal's own bearing (the nearest ray to beta = 7 deg is at 6 deg).
  EXPECT_DOUBLE_EQ(avoider.targetBearing(7.0, reading, 3.0), 6.0);
  // A wall ahead from -21 to +30 deg (rays 53-70) at 0.4 m. A free bearing needs every ray within 12 deg
  // free: on the right -36 (its rays -48..-24; -33 still has the ray at -21), on the left 45 (33..57; 42
  // still has the ray at 30). beta = 0: -36 is the nearer.
  for (int i = 53; i <= 70; ++i)
    reading.ranges[static_cast<std::size_t>(i)] = 0.4;
  EXPECT_DOUBLE_EQ(avoider.targetBearing(0.0, reading, 3.0), -36.0);
  EXPECT_EQ(avoider.selectAction(Observation(60), avoiderInfo(0.0, 3.0, reading)),
            static_cast<int>(Gait::RIGHT_SERPENTINE));
  // The goal on the left: through the gap on the left.
  EXPECT_DOUBLE_EQ(avoider.targetBearing(40.0, reading, 3.0), 45.0);
  // The goal nearer than the wall: the wall does not count (nothing nearer than the goal's distance).
  EXPECT_DOUBLE_EQ(avoider.targetBearing(0.0, reading, 0.3), 0.0);
  // Walled in all around: no free bearing; it turns to the side that sees farther (the left at 1.5 m).
  RangeReading boxed = emptyReading();
  for (int i = 0; i < 121; ++i)
    boxed.ranges[static_cast<std::size_t>(i)] = i > 60 ? 0.5 : 0.3;
  EXPECT_TRUE(std::isnan(avoider.targetBearing(0.0, boxed, 3.0)));
  EXPECT_EQ(avoider.selectAction(Observation(60), avoiderInfo(0.0, 3.0, boxed)),
            static_cast<int>(Gait::LEFT_SERPENTINE));
  // No reading (no obstacles): the heuristic.
  EXPECT_EQ(avoider.selectAction(Observation(60), avoiderInfo(40.0, 3.0, std::nullopt)),
            static_cast<int>(Gait::LEFT_SERPENTINE));
  EXPECT_THROW(ReactiveAvoiderPolicy(15.0, 0.0), ConfigError);
  EXPECT_EQ(makeBaselinePolicy("avoider", 3, 15.0)->name(), "avoider");
}

}  // namespace
}  // namespace snake_ddqn
