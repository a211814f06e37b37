// Obstacles in the SnakeWorld: their paths, the range sensor against hand-placed boxes and cylinders
// (hand-computed distances, misses), real contact (the snake is blocked and pushed, kinematic obstacles are
// not), and a world without obstacles that is exactly today's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "snake_ddqn/sim/snake_simulator.h"
#include "snake_ddqn/sim/terrain.h"

#include "obstacle_test_util.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
// Bullet's convex ray cast stops within its tolerance of the surface (the shapes' margin is 1 mm).
constexpr double kRayTolerance = 0.003;  // [m]

using test::box;
using test::cylinder;

class ObstacleWorldTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    snake_ = loadSnakeConfig(kConfigDir + "/snake.yaml");
    gaits_ = loadGaitConfig(kConfigDir + "/gaits.yaml");
    terrain_ = TerrainLibrary::load(kConfigDir + "/terrains.yaml").get("default");
  }
  SnakeConfig snake_;
  GaitConfig gaits_;
  TerrainConfig terrain_;
};

TEST(ObstaclePath, PositionsAlongASegmentAndACircle)
{
  Obstacle o = box(0.0, 0.0, 0.2, 0.2);
  o.motion = ObstacleMotion::SEGMENT;
  o.to_x = 1.0;
  o.to_y = 0.0;
  o.speed = 0.5;  // 2 s out, 2 s back
  const double times[] = { 0.0, 1.0, 2.0, 3.0, 4.0, 5.0 };
  const double xs[] = { 0.0, 0.5, 1.0, 0.5, 0.0, 0.5 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(obstaclePositionAt(o, times[i]).x, xs[i], 1e-12) << "t = " << times[i];
    EXPECT_NEAR(obstaclePositionAt(o, times[i]).y, 0.0, 1e-12);
  }
  EXPECT_NEAR(obstacleVelocityAt(o, 1.0).x, 0.5, 1e-12);
  EXPECT_NEAR(obstacleVelocityAt(o, 3.0).x, -0.5, 1e-12);  // on the way back

  Obstacle c = cylinder(1.0, 0.0, 0.1);
  c.motion = ObstacleMotion::CIRCLE;
  c.centre_x = 0.0;
  c.centre_y = 0.0;
  c.speed = kPi / 2;  // a quarter of the unit circle per second, counter-clockwise
  EXPECT_NEAR(obstaclePositionAt(c, 1.0).x, 0.0, 1e-12);
  EXPECT_NEAR(obstaclePositionAt(c, 1.0).y, 1.0, 1e-12);
  EXPECT_NEAR(obstaclePositionAt(c, 2.0).x, -1.0, 1e-12);
  EXPECT_NEAR(obstacleVelocityAt(c, 0.0).y, kPi / 2, 1e-12);
  EXPECT_NEAR(obstacleBoundingRadius(box(0, 0, 0.6, 0.8)), 0.5, 1e-12);
}

TEST_F(ObstacleWorldTest, RaysMeasureTheDistanceToBoxesAndCylinders)
{
  SnakeWorld world(snake_, terrain_);
  world.reset(0.0, 0.0, 0.0);  // head at the origin heading +x: the nose at x = 0.05
  // A box ahead (near face x = 0.9), a cylinder on the left (centre (0.05, 1), radius 0.1), a turned box on
  // the right: a 0.2 m square turned 45 degrees, its corner towards the snake at y = -1 + 0.1 sqrt(2).
  world.setObstacles({ box(1.0, 0.0, 0.2, 0.4), cylinder(0.05, 1.0, 0.1), box(0.05, -1.0, 0.2, 0.2, kPi / 4) });
  RangeSensorConfig sensor;  // 121 rays of 3 degrees from -180: ray 60 straight ahead, 90 left, 30 right
  sensor.range_max = 2.0;
  const std::vector<double> ranges = world.rangeScan(sensor);
  ASSERT_EQ(ranges.size(), 121u);
  EXPECT_NEAR(ranges[60], 0.85, kRayTolerance);
  EXPECT_NEAR(ranges[90], 0.9, kRayTolerance);
  EXPECT_NEAR(ranges[30], 1.0 - 0.1 * std::sqrt(2.0), kRayTolerance);
  // 3 degrees off the axis the ray still meets the box's face, at 0.85 / cos(3 deg).
  EXPECT_NEAR(ranges[61], 0.85 / std::cos(3.0 * kPi / 180.0), kRayTolerance);
  // Behind the head and diagonally nothing is within range.
  EXPECT_TRUE(std::isinf(ranges[0]));
  EXPECT_TRUE(std::isinf(ranges[120]));
  EXPECT_TRUE(std::isinf(ranges[75]));
  // Rays see neither the ground nor the snake's own body (straight behind the nose, ray 0 runs along it).
  world.setObstacles({});
  for (double r : world.rangeScan(sensor))
    EXPECT_TRUE(std::isinf(r)) << r;
  // Beyond range_max: a miss.
  world.setObstacles({ box(1.0, 0.0, 0.2, 0.4) });
  sensor.range_max = 0.5;
  EXPECT_TRUE(std::isinf(world.rangeScan(sensor)[60]));
  // A narrower fan: 3 rays over 90 degrees, -45, 0 and +45 about the heading.
  sensor.range_max = 2.0;
  sensor.rays = 3;
  sensor.field_of_view = 90.0;
  const std::vector<double> fan = world.rangeScan(sensor);
  EXPECT_NEAR(fan[1], 0.85, kRayTolerance);
  EXPECT_TRUE(std::isinf(fan[0]) || fan[0] > 1.0);
}

TEST_F(ObstacleWorldTest, RaysTurnWithTheHead)
{
  SnakeWorld world(snake_, terrain_);
  world.reset(0.0, 0.0, kPi / 2);  // heading +y: the nose at (0, 0.05)
  world.setObstacles({ box(0.0, 1.0, 0.4, 0.2) });  // near face y = 0.9
  const std::vector<double> ranges = world.rangeScan(RangeSensorConfig());
  EXPECT_NEAR(ranges[60], 0.85, kRayTolerance);
  EXPECT_TRUE(std::isinf(ranges[90]));
}

TEST_F(ObstacleWorldTest, AWallBlocksTheSnakeAndItsContactIsCounted)
{
  SnakeSimulator free_sim(snake_, gaits_, terrain_);
  SnakeSimulator walled_sim(snake_, gaits_, terrain_);
  free_sim.reset(0.0, 0.0, 0.0);
  walled_sim.reset(0.0, 0.0, 0.0);
  // A wall across the path, its face 0.15 m ahead of the nose.
  walled_sim.world().setObstacles({ box(0.3, 0.0, 0.2, 2.0) });
  int touching_actions = 0;
  for (int a = 0; a < 8; ++a)
  {
    ASSERT_TRUE(free_sim.executeAction(Gait::RECTILINEAR));
    int most = 0;
    ASSERT_TRUE(walled_sim.executeAction(Gait::RECTILINEAR, [&](const SnakeWorld& w) {
      most = std::max(most, w.obstacleContactLinks());
    }));
    touching_actions += most > 0;
    // The head never enters the wall (face at x = 0.2; the head's centre stays half a link short of it).
    EXPECT_LT(walled_sim.world().headX(), 0.2 - 0.04) << "action " << a;
  }
  EXPECT_GT(free_sim.world().headX(), 0.4) << "without the wall rectilinear passes x = 0.4 in 8 actions";
  EXPECT_GE(touching_actions, 1);
  // The static wall did not move.
  EXPECT_NEAR(walled_sim.world().obstaclePoses().at(0).x, 0.3, 1e-6);  // Bullet stores floats
}

TEST_F(ObstacleWorldTest, AMovingObstacleFollowsItsPathAndPushesTheSnake)
{
  SnakeWorld world(snake_, terrain_);
  world.reset(0.0, 0.0, 0.0);  // the body lies along -x from the head at the origin, at rest
  // A wide plate sweeping in from -y across the middle of the body at 0.2 m/s.
  Obstacle plate = box(-0.5, -0.5, 0.6, 0.1);
  plate.motion = ObstacleMotion::SEGMENT;
  plate.to_x = -0.5;
  plate.to_y = 0.5;
  plate.speed = 0.2;
  world.setObstacles({ plate });
  world.setJointTargets(std::vector<double>(static_cast<std::size_t>(snake_.body.link_count - 1), 0.0));
  const double start_y = world.linkPoses()[5].y;
  int most_links = 0;
  const int steps = static_cast<int>(std::round(3.5 / snake_.physics.time_step));  // 3.5 s: the plate at y = 0.2
  for (int i = 0; i < steps; ++i)
  {
    world.step();
    most_links = std::max(most_links, world.obstacleContactLinks());
  }
  ASSERT_FALSE(world.blownUp());
  const ObstaclePose pose = world.obstaclePoses().at(0);
  const PlanePoint expected = obstaclePositionAt(plate, world.time());
  EXPECT_NEAR(pose.x, expected.x, 1e-6);
  EXPECT_NEAR(pose.y, expected.y, 1e-6);  // kinematic: the snake did not hold it back
  EXPECT_GE(most_links, 3);               // the plate (0.6 m long) meets several links at once
  // Pushed: the middle link is ahead of the plate's front face (y = 0.2 + 0.05), it was at y = 0.
  EXPECT_GT(world.linkPoses()[5].y, start_y + 0.2);
}

TEST_F(ObstacleWorldTest, WithoutObstaclesTheWorldIsExactlyTodays)
{
  SnakeSimulator plain(snake_, gaits_, terrain_);
  SnakeSimulator cleared(snake_, gaits_, terrain_);
  cleared.world().setObstacles({ box(5.0, 5.0, 0.2, 0.2) });
  cleared.world().setObstacles({});
  plain.reset(0.3, -0.2, 0.7);
  cleared.reset(0.3, -0.2, 0.7);
  for (int a = 0; a < 3; ++a)
  {
    ASSERT_TRUE(plain.executeAction(Gait::LEFT_SERPENTINE));
    ASSERT_TRUE(cleared.executeAction(Gait::LEFT_SERPENTINE));
  }
  const auto p = plain.world().linkPoses(), c = cleared.world().linkPoses();
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    EXPECT_EQ(p[i].x, c[i].x) << "link " << i;
    EXPECT_EQ(p[i].y, c[i].y) << "link " << i;
    EXPECT_EQ(p[i].qz, c[i].qz) << "link " << i;
  }
  EXPECT_EQ(cleared.world().obstacleContactLinks(), 0);
  EXPECT_TRUE(cleared.world().obstaclePoses().empty());
}

TEST_F(ObstacleWorldTest, ObstaclesStayAfterAReset)
{
  SnakeWorld world(snake_, terrain_);
  world.setObstacles({ box(1.0, 0.0, 0.2, 0.4) });
  world.reset(0.0, 0.0, 0.0);
  EXPECT_NEAR(world.rangeScan(RangeSensorConfig())[60], 0.85, kRayTolerance);
  EXPECT_EQ(world.obstacles().size(), 1u);
}

TEST_F(ObstacleWorldTest, BadObstaclesAndSensorsAreClearErrors)
{
  SnakeWorld world(snake_, terrain_);
  Obstacle flat = box(0.0, 0.0, 0.2, -0.1);
  try
  {
    world.setObstacles({ box(1, 1, 0.2, 0.2), flat });
    FAIL() << "a negative width was accepted";
  }
  catch (const ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("obstacle 1"), std::string::npos) << what;
    EXPECT_NE(what.find("'width'"), std::string::npos) << what;
    EXPECT_NE(what.find("'-0.1'"), std::string::npos) << what;
  }
  EXPECT_TRUE(world.obstacles().empty()) << "a refused list changes nothing";
  Obstacle fast = cylinder(0, 0, 0.1);
  fast.speed = -1.0;
  EXPECT_THROW(world.setObstacles({ fast }), ConfigError);
  RangeSensorConfig one_ray;
  one_ray.rays = 1;
  EXPECT_THROW(world.rangeScan(one_ray), ConfigError);
  RangeSensorConfig wide;
  wide.field_of_view = 400.0;
  EXPECT_THROW(world.rangeScan(wide), ConfigError);
}

}  // namespace
}  // namespace snake_ddqn
