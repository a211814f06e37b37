// Obstacle layouts: the shipped file, random draws (deterministic, clear of start and goal, inside the arena,
// redrawn when blocked), the reachability grid on hand-made walls, obstacle paths over time, bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/navigation/global_planner.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

#include "config_test_util.h"
#include "layout_test_util.h"
#include "obstacle_test_util.h"
#include "process_util.h"

using namespace snake_ddqn;
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;
using snake_ddqn::test::libraryOf;

namespace
{
const std::string& kShippedFile = test::kShippedLayoutsFile;
const ArenaBox& kArena = test::kTaskArena;
constexpr double kBody = test::kSnakeBody;
constexpr double kTolerance = 1e-9;
/// A map layout up to its list of obstacles (a test adds them).
const std::string kMapHead =
    "    map:\n      start: {x: -1.8, y: 0.0}\n      goal: {x: 2.2, y: 0.0}\n      obstacles:\n";

ObstacleLayout layoutOf(const std::string& text)
{
  return libraryOf("layouts:\n  test:\n" + text).get("test");
}

using test::box;
using test::cylinder;
using test::sameLayout;

/// A start and goal as the task draws them: 0.5 m inside the arena edge, at least 2 m apart.
void drawStartAndGoal(std::mt19937_64& rng, StartPose& start, PlanePoint& goal)
{
  start = { uniformReal(rng, -2.5, 2.5), uniformReal(rng, -1.5, 1.5), uniformReal(rng, -M_PI, M_PI) };
  do
    goal = { uniformReal(rng, -2.5, 2.5), uniformReal(rng, -1.5, 1.5) };
  while (std::hypot(goal.x - start.x, goal.y - start.y) < 2.0);
}

/// One period of an obstacle's path [s] (0 for a static one).
double pathPeriod(const Obstacle& o)
{
  if (o.motion == ObstacleMotion::SEGMENT)
    return 2.0 * std::hypot(o.to_x - o.x, o.to_y - o.y) / o.speed;
  if (o.motion == ObstacleMotion::CIRCLE)
    return 2.0 * M_PI * std::hypot(o.x - o.centre_x, o.y - o.centre_y) / o.speed;
  return 0.0;
}

/// The corners of a box's footprint (or the four extreme points of a cylinder's) where it is at time t.
std::vector<PlanePoint> footprintExtremes(const Obstacle& o, double t)
{
  const PlanePoint c = obstaclePositionAt(o, t);
  if (o.shape == ObstacleShape::CYLINDER)
    return { { c.x + o.radius, c.y }, { c.x - o.radius, c.y }, { c.x, c.y + o.radius }, { c.x, c.y - o.radius } };
  std::vector<PlanePoint> corners;
  for (const double sl : { -0.5, 0.5 })
    for (const double sw : { -0.5, 0.5 })
      corners.push_back({ c.x + sl * o.length * std::cos(o.yaw) - sw * o.width * std::sin(o.yaw),
                          c.y + sl * o.length * std::sin(o.yaw) + sw * o.width * std::cos(o.yaw) });
  return corners;
}
}  // namespace

// ---- geometry, hand-computed -----------------------------------------------------------------------------

TEST(ObstaclePath, SegmentAndCircleAtHandComputedTimes)
{
  Obstacle segment = box(0.0, 0.0, 0.2, 0.2);
  segment.motion = ObstacleMotion::SEGMENT;
  segment.to_x = 2.0;
  segment.speed = 0.5;  // 4 s out, 4 s back
  const std::pair<double, double> expected_x[] = { { 0.0, 0.0 }, { 1.0, 0.5 }, { 4.0, 2.0 },
                                                   { 5.0, 1.5 }, { 8.0, 0.0 }, { 9.0, 0.5 } };
  for (const auto& [t, x] : expected_x)
  {
    EXPECT_NEAR(obstaclePositionAt(segment, t).x, x, 1e-12) << "t " << t;
    EXPECT_NEAR(obstaclePositionAt(segment, t).y, 0.0, 1e-12) << "t " << t;
  }
  Obstacle circle = cylinder(1.0, 0.0, 0.1);
  circle.motion = ObstacleMotion::CIRCLE;
  circle.speed = M_PI / 2.0;  // radius 1 m: a quarter turn a second, counter-clockwise
  const PlanePoint at1 = obstaclePositionAt(circle, 1.0), at2 = obstaclePositionAt(circle, 2.0),
                   at4 = obstaclePositionAt(circle, 4.0);
  EXPECT_NEAR(at1.x, 0.0, 1e-12);
  EXPECT_NEAR(at1.y, 1.0, 1e-12);
  EXPECT_NEAR(at2.x, -1.0, 1e-12);
  EXPECT_NEAR(at2.y, 0.0, 1e-12);
  EXPECT_NEAR(at4.x, 1.0, 1e-12);
  EXPECT_NEAR(at4.y, 0.0, 1e-12);
}

TEST(ObstacleGeometry, FootprintDistanceOfATurnedBoxAndACylinder)
{
  // 0.4 m long along yaw 90 deg: it spans x in [0.9, 1.1], y in [0.8, 1.2].
  const Obstacle turned = box(1.0, 1.0, 0.4, 0.2, M_PI / 2.0);
  EXPECT_NEAR(footprintDistance(turned, 0.0, { 1.5, 1.0 }), 0.4, 1e-12);
  EXPECT_NEAR(footprintDistance(turned, 0.0, { 1.0, 1.5 }), 0.3, 1e-12);
  EXPECT_NEAR(footprintDistance(turned, 0.0, { 1.4, 1.6 }), 0.5, 1e-12);
  EXPECT_EQ(footprintDistance(turned, 0.0, { 1.05, 1.15 }), 0.0);
  const Obstacle post = cylinder(0.0, 0.0, 0.2);
  EXPECT_NEAR(footprintDistance(post, 0.0, { 1.0, 0.0 }), 0.8, 1e-12);
  EXPECT_EQ(footprintDistance(post, 0.0, { 0.1, 0.1 }), 0.0);
}

TEST(ObstacleGeometry, PathClearanceToPointsAndSegments)
{
  const Obstacle bar = box(0.0, 0.0, 1.0, 0.2);  // x in [-0.5, 0.5], y in [-0.1, 0.1]
  EXPECT_NEAR(pathClearance(bar, { -1.0, 0.5 }, { 1.0, 0.5 }), 0.4, 1e-12);
  EXPECT_EQ(pathClearance(bar, { 0.0, -1.0 }, { 0.0, 1.0 }), 0.0);  // through it, no end point inside
  EXPECT_NEAR(pathClearance(bar, { 2.0, 0.0 }, { 3.0, 0.0 }), 1.5, 1e-12);
  EXPECT_NEAR(pathClearance(bar, { 1.0, 1.1 }, { 1.0, 1.1 }), 0.5 * std::sqrt(5.0), 1e-12);  // a point
  Obstacle sliding = cylinder(0.0, 0.0, 0.1);
  sliding.motion = ObstacleMotion::SEGMENT;
  sliding.to_x = 2.0;
  sliding.speed = 0.1;
  EXPECT_NEAR(pathClearance(sliding, { 1.0, 1.0 }, { 1.0, 1.0 }), 0.9, 1e-12);
  Obstacle circling = cylinder(1.0, 0.0, 0.1);
  circling.motion = ObstacleMotion::CIRCLE;
  circling.speed = 0.1;
  EXPECT_NEAR(pathClearance(circling, { 0.0, 0.0 }, { 0.0, 0.0 }), 0.9, 1e-12);   // the circle's centre
  EXPECT_NEAR(pathClearance(circling, { 2.0, -1.0 }, { 2.0, 1.0 }), 0.9, 1e-12);  // outside it
  EXPECT_EQ(pathClearance(circling, { 0.0, 0.0 }, { 2.0, 0.0 }), 0.0);           // across it
}

TEST(ObstacleGeometry, InsideArenaOverTheWholePath)
{
  EXPECT_TRUE(insideArena(box(2.95, 0.0, 0.1, 4.0), kArena));  // a wall flush with two edges
  EXPECT_FALSE(insideArena(box(2.95, 0.0, 0.1, 4.0, 0.1), kArena));
  EXPECT_FALSE(insideArena(cylinder(0.0, 1.9, 0.2), kArena));
  Obstacle sliding = cylinder(0.0, 0.0, 0.2);
  sliding.motion = ObstacleMotion::SEGMENT;
  sliding.to_x = 2.9;  // its far end pokes out
  EXPECT_FALSE(insideArena(sliding, kArena));
  Obstacle circling = cylinder(0.0, 1.0, 0.2);
  circling.motion = ObstacleMotion::CIRCLE;  // about the origin: reaches y = -1.2 .. 1.2
  EXPECT_TRUE(insideArena(circling, kArena));
  circling.y = 1.9;
  EXPECT_FALSE(insideArena(circling, kArena));
}

// ---- reachability on hand-made layouts -------------------------------------------------------------------

TEST(GoalReachable, AWallAcrossTheArenaBlocksAndAGapOpensIt)
{
  const StartPose start{ -2.0, 0.0, 0.0 };
  const PlanePoint goal{ 2.0, 0.0 };
  // x in [-0.05, 0.05], the whole height of the arena.
  EXPECT_FALSE(goalReachable({ box(0.0, 0.0, 0.1, 4.0) }, kArena, start, goal, 0.5, 0.15, 0.05));
  EXPECT_TRUE(goalReachable({}, kArena, start, goal, 0.5, 0.15, 0.05));
  // A 0.6 m gap at y in [0.5, 1.1]: 0.3 m of it stay free after growing both sides by 0.15 m.
  const std::vector<Obstacle> gap = { box(0.0, -0.75, 0.1, 2.5), box(0.0, 1.55, 0.1, 0.9) };
  EXPECT_TRUE(goalReachable(gap, kArena, start, goal, 0.5, 0.15, 0.05));
  // Grown by 0.31 m each side nothing of it is left.
  EXPECT_FALSE(goalReachable(gap, kArena, start, goal, 0.5, 0.31, 0.05));
  // A 0.25 m gap (y in [0.5, 0.75]) is closed by 0.15 m on each side.
  const std::vector<Obstacle> narrow = { box(0.0, -0.75, 0.1, 2.5), box(0.0, 1.375, 0.1, 1.25) };
  EXPECT_FALSE(goalReachable(narrow, kArena, start, goal, 0.5, 0.15, 0.05));
}

TEST(GoalReachable, TheGoalRadiusCountsAndTheStartMustBeFree)
{
  const std::vector<Obstacle> wall = { box(0.0, 0.0, 0.1, 4.0) };
  // Goal 0.5 m behind the wall, reached within 1.0 m: the free cells at x <= -0.2 are 0.7 m from it.
  EXPECT_TRUE(goalReachable(wall, kArena, { -2.0, 0.0, 0.0 }, { 0.5, 0.0 }, 1.0, 0.15, 0.05));
  EXPECT_FALSE(goalReachable(wall, kArena, { -2.0, 0.0, 0.0 }, { 0.5, 0.0 }, 0.6, 0.15, 0.05));
  // The head within `inflate` of a post: its cell is blocked.
  EXPECT_FALSE(goalReachable({ cylinder(-1.9, 0.0, 0.05) }, kArena, { -2.0, 0.0, 0.0 }, { 2.0, 0.0 }, 0.5, 0.15,
                             0.05));
  // A head outside the arena.
  EXPECT_FALSE(goalReachable({}, kArena, { -3.5, 0.0, 0.0 }, { 2.0, 0.0 }, 0.5, 0.15, 0.05));
}

TEST(GoalReachable, MovingObstaclesCountWhereTheyAreAtTimeZero)
{
  const StartPose start{ -2.0, 0.0, 0.0 };
  const PlanePoint goal{ 2.0, 0.0 };
  std::vector<Obstacle> gap = { box(0.0, -0.75, 0.1, 2.5), box(0.0, 1.55, 0.1, 0.9) };
  Obstacle plug = box(0.0, 0.8, 0.3, 0.6);  // sits in the gap at time 0, then slides to x = 1
  plug.motion = ObstacleMotion::SEGMENT;
  plug.to_x = 1.0;
  plug.to_y = 0.8;
  plug.speed = 0.1;
  gap.push_back(plug);
  EXPECT_FALSE(goalReachable(gap, kArena, start, goal, 0.5, 0.15, 0.05));
  std::swap(gap.back().x, gap.back().to_x);  // starts at x = 1, slides into the gap later
  EXPECT_TRUE(goalReachable(gap, kArena, start, goal, 0.5, 0.15, 0.05));
}

// ---- the shipped file ------------------------------------------------------------------------------------

TEST(ShippedObstacleLayouts, EveryLayoutLoadsAndPassesTheArenaChecks)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  const std::vector<std::string> expected = { "random_static", "random_moving", "random_blocking",
                                              "random_blocking_moving", "random_walls_moving", "random_long_walls",
                                              "random_mixed_walls", "wall_gap", "pegboard", "corridor_bend",
                                              "crossing", "dead_end_line", "dead_end_angle", "maze_two_turns",
                                              "far_gap", "zig_zag" };
  EXPECT_EQ(library.names(), expected);
  for (const std::string& name : library.names())
  {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(checkLayout(library.get(name), kArena, kBody, ReachabilityGrid{}));
  }
  ASSERT_NE(library.get("random_static").random(), nullptr);
  EXPECT_EQ(library.get("random_static").random()->count, 6);
  EXPECT_EQ(library.get("random_moving").random()->count, 8);
  EXPECT_EQ(library.get("random_moving").random()->moving, 2);
  EXPECT_EQ(library.get("random_blocking").random()->count, 6);
  EXPECT_EQ(library.get("random_blocking").random()->on_line, 3);
  int moving = 0;
  for (const Obstacle& o : library.get("crossing").map()->obstacles)
    moving += o.motion != ObstacleMotion::STATIC && o.speed > 0.0;
  EXPECT_EQ(moving, 2);
}

TEST(ShippedObstacleLayouts, EveryMapIsReachableAndBlocksTheStraightLine)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  int maps = 0;
  for (const std::string& name : library.names())
  {
    const FixedMap* map = library.get(name).map();
    if (!map)
      continue;
    SCOPED_TRACE(name);
    ++maps;
    EXPECT_TRUE(goalReachable(map->obstacles, kArena, map->start, map->goal, 1.0, 0.15, 0.05));
    // Reachable with the body's half width and sway at a finer grid too.
    EXPECT_TRUE(goalReachable(map->obstacles, kArena, map->start, map->goal, 1.0, 0.15, 0.025));
    // Some obstacle (somewhere on its path) stands on the straight line from the head to the goal, beyond the
    // goal's radius: the map is not the obstacle-free task.
    const PlanePoint head{ map->start.x, map->start.y };
    const double distance = std::hypot(map->goal.x - head.x, map->goal.y - head.y);
    const PlanePoint entry{ map->goal.x + (head.x - map->goal.x) / distance,
                            map->goal.y + (head.y - map->goal.y) / distance };
    bool blocked = false;
    for (const Obstacle& o : map->obstacles)
      blocked = blocked || pathClearance(o, head, entry) == 0.0;
    EXPECT_TRUE(blocked);
    // The map's own obstacles, whatever the seed, start and goal passed.
    EXPECT_TRUE(sameLayout(drawLayout(library.get(name), kArena, { 0.0, 0.0, 0.0 }, { 1.0, 1.0 }, kBody, 7),
                           map->obstacles));
  }
  EXPECT_EQ(maps, 9);  // four of the obstacle task, five with long ways round
}

TEST(ShippedObstacleLayouts, EveryLayoutReadsBackEqualFromItsValuesInEffect)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  YAML::Node again(YAML::NodeType::Map);
  for (const std::string& name : library.names())
    again["layouts"][name] = obstacleLayoutToYaml(library.get(name));
  YAML::Emitter text;
  text << again;
  const ObstacleLayoutLibrary read_back = libraryOf(text.c_str());
  ASSERT_EQ(read_back.names(), library.names());
  const PlanePoint goal{ 1.8, -0.7 };
  for (const std::string& name : library.names())
  {
    SCOPED_TRACE(name);
    const ObstacleLayout& a = library.get(name);
    const ObstacleLayout& b = read_back.get(name);
    EXPECT_EQ(a.random() != nullptr, b.random() != nullptr);
    // The same obstacles for the same episode, and the same values in effect.
    EXPECT_TRUE(sameLayout(drawLayout(a, kArena, { -1.5, 0.5, 0.3 }, goal, kBody, 5),
                           drawLayout(b, kArena, { -1.5, 0.5, 0.3 }, goal, kBody, 5)));
    YAML::Emitter first, second;
    first << obstacleLayoutToYaml(a);
    second << obstacleLayoutToYaml(b);
    EXPECT_EQ(std::string(first.c_str()), std::string(second.c_str()));
    if (a.map())
    {
      EXPECT_EQ(a.map()->start.yaw, b.map()->start.yaw);
      EXPECT_EQ(a.map()->goal.x, b.map()->goal.x);
    }
  }
}

// ---- random draws ----------------------------------------------------------------------------------------

TEST(RandomLayoutDraw, DeterministicFromTheSeedAndDifferentForAnother)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  const StartPose start{ -1.5, 0.5, 0.3 };
  const PlanePoint goal{ 1.8, -0.7 };
  for (const char* name : { "random_static", "random_moving" })
  {
    SCOPED_TRACE(name);
    const ObstacleLayout& layout = library.get(name);
    const std::vector<Obstacle> a = drawLayout(layout, kArena, start, goal, kBody, 42);
    EXPECT_EQ(a.size(), static_cast<std::size_t>(layout.random()->count));
    EXPECT_TRUE(sameLayout(a, drawLayout(layout, kArena, start, goal, kBody, 42)));
    // A library loaded again (another program) draws the same.
    EXPECT_TRUE(sameLayout(a, drawLayout(ObstacleLayoutLibrary::load(kShippedFile).get(name), kArena, start, goal,
                                         kBody, 42)));
    EXPECT_FALSE(sameLayout(a, drawLayout(layout, kArena, start, goal, kBody, 43)));
  }
  // random_moving: the obstacles of random_static (the same static spec) plus two moving ones.
  const std::vector<Obstacle> still = drawLayout(library.get("random_static"), kArena, start, goal, kBody, 42);
  const std::vector<Obstacle> moving = drawLayout(library.get("random_moving"), kArena, start, goal, kBody, 42);
  ASSERT_EQ(moving.size(), 8u);
  EXPECT_TRUE(sameLayout(still, std::vector<Obstacle>(moving.begin(), moving.begin() + 6)));
  for (std::size_t i = 0; i < moving.size(); ++i)
    EXPECT_EQ(moving[i].motion != ObstacleMotion::STATIC, i >= 6) << i;
}

TEST(RandomLayoutDraw, PlanksTakeTheirLengthFromBoxLengthAndTheirWidthFromBoxSide)
{
  const ObstacleLayout planks =
      layoutOf("    random: {count: 6, shapes: [box], box_length: [1.0, 2.0], box_side: [0.1, 0.2], clearance: 0.3}\n");
  const ObstacleLayout crates = layoutOf("    random: {count: 6, shapes: [box], box_side: [0.1, 0.2], clearance: 0.3}\n");
  EXPECT_NO_THROW(checkLayout(planks, kArena, kBody, ReachabilityGrid{}));
  const StartPose start{ -2.0, 0.0, 0.0 };
  const PlanePoint goal{ 2.0, 0.0 };
  for (std::uint64_t seed = 0; seed < 30; ++seed)
  {
    const std::optional<std::vector<Obstacle>> drawn =
        drawRandomObstacles(*planks.random(), kArena, start, goal, kBody, layoutAttemptSeed(seed, 0));
    const std::optional<std::vector<Obstacle>> without =
        drawRandomObstacles(*crates.random(), kArena, start, goal, kBody, layoutAttemptSeed(seed, 0));
    if (!drawn || !without)
      continue;  // a placement that found no room: not what this test is about
    for (std::size_t i = 0; i < drawn->size(); ++i)
    {
      const Obstacle& o = (*drawn)[i];
      EXPECT_GE(o.length, 1.0);
      EXPECT_LT(o.length, 2.0);
      EXPECT_GE(o.width, 0.1);
      EXPECT_LT(o.width, 0.2);
    }
    // The same draws in the same order: the first plank's width is the first crate's (same generator state).
    EXPECT_EQ((*drawn)[0].width, (*without)[0].width);
    EXPECT_EQ((*drawn)[0].yaw, (*without)[0].yaw);
  }
  // Written back and read again (the values in effect of a run).
  const YAML::Node written = obstacleLayoutToYaml(planks);
  EXPECT_EQ(written["random"]["box_length"][1].as<double>(), 2.0);
  EXPECT_FALSE(obstacleLayoutToYaml(crates)["random"]["box_length"].IsDefined());
}

TEST(RandomLayoutDraw, ClearOfTheStartBodyAndTheGoalAndInsideTheArenaOverManySeeds)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  std::mt19937_64 rng(2024);
  int moving_seen = 0, segments = 0, circles = 0;
  for (const char* name :
       { "random_static", "random_moving", "random_blocking", "random_blocking_moving", "random_walls_moving",
         "random_long_walls" })
  {
    const ObstacleLayout& layout = library.get(name);
    const double clearance = layout.random()->clearance;
    for (std::uint64_t seed = 0; seed < 150; ++seed)
    {
      StartPose start;
      PlanePoint goal;
      drawStartAndGoal(rng, start, goal);
      const std::vector<Obstacle> obstacles = drawLayout(layout, kArena, start, goal, kBody, seed);
      ASSERT_EQ(obstacles.size(), static_cast<std::size_t>(layout.random()->count));
      EXPECT_TRUE(goalReachable(obstacles, kArena, start, goal, 1.0, 0.15, 0.05)) << name << " seed " << seed;
      const PlanePoint tail = startTail(start, kBody);
      for (const Obstacle& o : obstacles)
      {
        const double period = pathPeriod(o);
        moving_seen += period > 0.0;
        segments += o.motion == ObstacleMotion::SEGMENT;
        circles += o.motion == ObstacleMotion::CIRCLE;
        // Sampled over one period of its path: 100 times, and the body every 0.01 m.
        for (int k = 0; k <= (period > 0.0 ? 100 : 0); ++k)
        {
          const double t = period * k / 100.0;
          EXPECT_GE(footprintDistance(o, t, goal), clearance - kTolerance) << name << " seed " << seed;
          for (int s = 0; s <= 110; ++s)
          {
            const PlanePoint p{ start.x + (tail.x - start.x) * s / 110.0, start.y + (tail.y - start.y) * s / 110.0 };
            ASSERT_GE(footprintDistance(o, t, p), clearance - kTolerance) << name << " seed " << seed << " t " << t;
          }
          for (const PlanePoint& corner : footprintExtremes(o, t))
            ASSERT_TRUE(std::fabs(corner.x) <= 3.0 + kTolerance && std::fabs(corner.y) <= 2.0 + kTolerance)
                << name << " seed " << seed << " t " << t;
        }
      }
    }
  }
  EXPECT_EQ(moving_seen, 3 * 2 * 150);  // three layouts with two moving each, 150 seeds
  EXPECT_GT(segments, 0);
  EXPECT_GT(circles, 0);
}

TEST(RandomLayoutDraw, OnLineObstaclesStandAcrossTheStraightLineAndTheOthersAnywhere)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  const ObstacleLayout& layout = library.get("random_blocking");
  const RandomLayout& random = *layout.random();
  ASSERT_EQ(random.on_line, 3);
  std::mt19937_64 rng(77);
  int others_on_line = 0, on_line_placed_elsewhere = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed)
  {
    StartPose start;
    PlanePoint goal;
    drawStartAndGoal(rng, start, goal);
    const std::vector<Obstacle> obstacles = drawLayout(layout, kArena, start, goal, kBody, seed);
    ASSERT_EQ(obstacles.size(), 6u);
    const PlanePoint head{ start.x, start.y };
    const double dx = goal.x - head.x, dy = goal.y - head.y, length = std::hypot(dx, dy);
    for (std::size_t i = 0; i < obstacles.size(); ++i)
    {
      const Obstacle& o = obstacles[i];
      // The centre's position along the line (0 at the head, 1 at the goal) and its distance off it [m].
      const double along = ((o.x - head.x) * dx + (o.y - head.y) * dy) / (length * length);
      const double off = std::fabs((o.x - head.x) * dy - (o.y - head.y) * dx) / length;
      const bool crosses = pathClearance(o, head, goal) == 0.0;
      if (static_cast<int>(i) < random.on_line && !(along >= 0.0 && along <= 1.0 && off <= random.line_offset))
        ++on_line_placed_elsewhere;  // the line had no room for it
      else if (static_cast<int>(i) < random.on_line)
      {
        EXPECT_GE(along, 0.0) << "seed " << seed << " obstacle " << i;
        EXPECT_LE(along, 1.0) << "seed " << seed << " obstacle " << i;
        EXPECT_LE(off, random.line_offset + kTolerance) << "seed " << seed << " obstacle " << i;
        EXPECT_TRUE(crosses) << "seed " << seed << " obstacle " << i;  // smallest half size 0.15 > offset 0.1 m
      }
      else
        others_on_line += crosses;
    }
  }
  // The three others are placed anywhere: few of their 300 cross the line (a 6 x 4 m arena); of the 300 for the
  // line only those of short lines or lines over the start body went elsewhere.
  EXPECT_LT(others_on_line, 100);
  EXPECT_LT(on_line_placed_elsewhere, 30);
}

TEST(RandomLayoutDraw, ABlockingDrawIsRedrawnFromTheNextAttemptSeed)
{
  // 30 large obstacles often wall the start or the goal in.
  const ObstacleLayout layout = layoutOf("    random: {count: 30, box_side: [0.5, 0.9], cylinder_radius: [0.25, 0.45], "
                                         "clearance: 0.3}\n");
  const StartPose start{ -2.0, 0.0, 0.0 };
  const PlanePoint goal{ 2.0, 0.0 };
  int redrawn = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed)
  {
    const std::optional<std::vector<Obstacle>> first =
        drawRandomObstacles(*layout.random(), kArena, start, goal, kBody, layoutAttemptSeed(seed, 0));
    ASSERT_TRUE(first.has_value());
    if (goalReachable(*first, kArena, start, goal, 1.0, 0.15, 0.05))
    {
      EXPECT_TRUE(sameLayout(*first, drawLayout(layout, kArena, start, goal, kBody, seed)));
      continue;
    }
    ++redrawn;
    int attempt = 1;
    std::optional<std::vector<Obstacle>> next;
    for (;; ++attempt)
    {
      ASSERT_LT(attempt, kMaxLayoutAttempts);
      next = drawRandomObstacles(*layout.random(), kArena, start, goal, kBody, layoutAttemptSeed(seed, attempt));
      if (next && goalReachable(*next, kArena, start, goal, 1.0, 0.15, 0.05))
        break;
    }
    const std::vector<Obstacle> drawn = drawLayout(layout, kArena, start, goal, kBody, seed);
    EXPECT_TRUE(sameLayout(drawn, *next)) << "seed " << seed << ": the first reachable draw is attempt " << attempt;
    EXPECT_TRUE(goalReachable(drawn, kArena, start, goal, 1.0, 0.15, 0.05));
  }
  EXPECT_GT(redrawn, 0) << "no seed needed a redraw: make the spec denser";
  EXPECT_LT(redrawn, 40);
}

TEST(RandomLayoutDraw, AnImpossibleSpecFailsWithAClearError)
{
  const StartPose start{ -1.0, 0.0, 0.0 };
  const PlanePoint goal{ 1.0, 0.0 };
  // 200 crates of 1.0-1.4 m cannot leave a path.
  const ObstacleLayout crowded =
      layoutOf("    random: {count: 200, shapes: [box], box_side: [1.0, 1.4], clearance: 0.2}\n");
  const std::string blocked = errorOf([&] { drawLayout(crowded, kArena, start, goal, kBody, 3); });
  expectContains(blocked, "test.yaml: layouts: test: random: key 'count': value '200'");
  expectContains(blocked, "blocked every path to the goal");
  // No point of the arena is 3 m from both the goal (1, 0) and the body from (-1, 0) to (-2.1, 0).
  const ObstacleLayout wide = layoutOf("    random: {count: 1, clearance: 3.0}\n");
  EXPECT_NO_THROW(checkLayout(wide, kArena, kBody, ReachabilityGrid{}));  // some start and goal would allow it
  const std::string no_room = errorOf([&] { drawLayout(wide, kArena, start, goal, kBody, 3); });
  expectContains(no_room, "test.yaml: layouts: test: random: key 'clearance': value '3.0'");
  expectContains(no_room, "10 draws did not place them all (10 draws for the episode of seed 3");
}

// ---- bad input -------------------------------------------------------------------------------------------

namespace
{
/// A layout's YAML (below "layouts: test:") and a part of the error it must give.
struct BadLayout
{
  std::string yaml;
  std::string error;
};

/// Each case's error from `use` (which loads, or loads and checks, the layout).
template <class Use>
void expectErrors(const std::vector<BadLayout>& cases, Use use)
{
  for (const BadLayout& c : cases)
  {
    SCOPED_TRACE(c.yaml);
    expectContains(errorOf([&] { use(c.yaml); }), c.error);
  }
}
}  // namespace

TEST(BadObstacleLayouts, MalformedFilesAndUnknownKeys)
{
  const std::string path = testing::TempDir() + "obstacles_malformed.yaml";
  std::ofstream(path) << "layouts:\n  a: {random: {count: 3}\n";
  expectContains(errorOf([&] { ObstacleLayoutLibrary::load(path); }), path + ": malformed YAML at line");
  std::remove(path.c_str());
  expectContains(errorOf([] { libraryOf("layout: {}\n"); }),
                 "test.yaml: unknown key 'layout' (did you mean 'layouts'?)");
  expectContains(errorOf([] { libraryOf("layouts: {}\n"); }), "no layout defined");
  expectErrors(
      {
          { "    random: {cout: 3}\n", "test.yaml: layouts: test: random: unknown key 'cout' (did you mean 'count'?)" },
          { "    randm: {count: 3}\n", "test.yaml: layouts: test: unknown key 'randm' (did you mean 'random'?)" },
          { "    {}\n", "neither 'random', 'map' nor 'mixture'" },
          { "    random: {}\n    map: {}\n", "more than one of 'random', 'map' and 'mixture'" },
          { "    random: {shapes: [box, sphere]}\n",
            "key 'shapes': value 'sphere' is invalid: expected a list of names out of box, cylinder" },
          { "    random: {shapes: [boxx]}\n", "(did you mean 'box'?)" },
          { "    random: {moving: 1, motions: [static]}\n",
            "key 'motions': value 'static' is invalid: expected a list of names out of segment, circle" },
          { kMapHead + "        - {shape: cylinder, raduis: 0.2}\n",
            "test.yaml: layouts: test: map: obstacles[0]: unknown key 'raduis' (did you mean 'radius'?)" },
          { kMapHead + "        - {shape: cone}\n",
            "obstacles[0]: key 'shape': value 'cone' is invalid: expected one of box, cylinder" },
          { kMapHead + "        - 3\n", "obstacles[0]: value '3' is invalid: expected a mapping" },
          { "    map: {goal: {x: 1.0, y: 0.0}}\n", "key 'start': value '<absent>'" },
          { "    map: {start: {x: 1.0}, goal: {x: 1.0, y: 0.0}}\n", "map: start: key 'y': value '<absent>'" },
      },
      layoutOf);
}

TEST(BadObstacleLayouts, SizesRangesAndCounts)
{
  expectErrors(
      {
          { "    random: {box_side: [-0.1, 0.3]}\n",
            "test.yaml: layouts: test: random: key 'box_side': value '[-0.1, 0.3]' is invalid: expected "
            "[min, max] with 0.001 <= min <= max <= 100.0 [m]" },
          { "    random: {cylinder_radius: [0.3, 0.1]}\n",
            "key 'cylinder_radius': value '[0.3, 0.1]' is invalid: expected [min, max] with" },
          { "    random: {speed: [0.0, 0.1]}\n", "key 'speed': value '[0.0, 0.1]'" },
          { "    random: {path_length: [0.5]}\n", "key 'path_length'" },
          { "    random: {height: 0}\n", "key 'height': value '0' is invalid" },
          { "    random: {count: -1}\n", "key 'count': value '-1' is invalid" },
          { "    random: {clearance: -0.5}\n", "key 'clearance': value '-0.5'" },
          { "    random: {count: 2, moving: 3}\n",
            "test.yaml: layouts: test: random: key 'moving': value '3' is invalid: expected at most count (2)" },
          { "    random: {shapes: []}\n", "key 'shapes': value '[]'" },
          { "    random: {count: 4, moving: 2, on_line: 3}\n",
            "test.yaml: layouts: test: random: key 'on_line': value '3' is invalid: expected at most the static "
            "obstacles, count - moving (2)" },
          { "    random: {line_offset: -0.1}\n", "key 'line_offset': value '-0.1' is invalid" },
          { kMapHead + "        - {shape: box, length: -0.2}\n",
            "obstacles[0]: key 'length': value '-0.2' is invalid" },
          { kMapHead + "        - {shape: cylinder, radius: 0.0}\n",
            "obstacles[0]: key 'radius': value '0.0' is invalid: expected a positive finite size [m]" },
          { kMapHead + "        - {shape: cylinder, x: 2.2, radius: 0.3}\n",
            "obstacles[0]: key 'x': value '2.2' is invalid: expected an obstacle that leaves the goal "
            "{x: 2.2, y: 0.0} free" },
          { kMapHead + "        - {shape: box, x: -1.8, length: 1.0}\n",
            "expected an obstacle that leaves the start {x: -1.8, y: 0.0} free" },
      },
      layoutOf);
}

TEST(BadObstacleLayouts, ArenaChecksOfMapsAndRandomLayouts)
{
  const auto check = [](const std::string& text) { checkLayout(layoutOf(text), kArena, kBody, ReachabilityGrid{}); };
  expectErrors(
      {
          // Heading -x from x = 2.2: the body reaches x = 3.3.
          { "    map: {start: {x: 2.2, y: 0.0, yaw: 3.14159}, goal: {x: 0.0, y: 0.0}}\n",
            "test.yaml: layouts: test: map: key 'start': value '{x: 2.2, y: 0.0, yaw: 3.14159}' is invalid: "
            "expected a start whose body (1.1 m behind the head) lies inside the arena" },
          { "    map: {start: {x: 0.0, y: 0.0}, goal: {x: 0.0, y: 2.5}}\n",
            "key 'goal': value '{x: 0.0, y: 2.5}' is invalid: expected a goal inside the arena" },
          { kMapHead + "        - {shape: cylinder, x: 0.0, y: 1.9, radius: 0.2}\n",
            "map: obstacles[0]: key 'x': value '0.0' is invalid: expected an obstacle inside the arena" },
          { kMapHead + "        - {shape: cylinder, x: -2.5, y: 0.0, radius: 0.2}\n",
            "expected a start body clear of obstacles[0]" },
          { kMapHead + "        - {shape: box, x: 0.0, y: 0.0, length: 0.1, width: 4.0}\n",
            "test.yaml: layouts: test: map: key 'obstacles': value '<a list of 1>' is invalid: expected a path "
            "from the start to within 1.0 m of the goal" },
          { "    random: {clearance: 7.3}\n",
            "test.yaml: layouts: test: random: key 'clearance': value '7.3' is invalid: expected less than the "
            "arena's diagonal" },
          { "    random: {shapes: [box], box_side: [0.5, 3.0]}\n",
            "random: key 'box_side': value '3.0' is invalid: expected an obstacle that fits into the arena" },
          // A 4.1 x 0.1 m plank reaches hypot(4.1, 0.1) / 2 = 2.05 m from its centre: over the half side 2.0 m.
          { "    random: {shapes: [box], box_length: [0.5, 4.1], box_side: [0.1, 0.1]}\n",
            "random: key 'box_length': value '4.1' is invalid: expected an obstacle that fits into the arena" },
          { "    random: {moving: 1, motions: [circle], path_length: [0.5, 1.9]}\n",
            "random: key 'path_length': value '1.9' is invalid: expected a circle path that fits" },
      },
      check);
  EXPECT_NO_THROW(check("    random: {moving: 0, path_length: [0.5, 1.9]}\n"));  // nothing moves
}

// The maps with long ways round (the global plan's maps): reachable, the straight line blocked, each goal clear
// of every wall by more than the goal radius even where the task's jitter moves it, and a plan the snake can
// follow (the global planner on the map known beforehand, with its turning circle) exists; the plans
// measured: dead_end_line 4.75 m, dead_end_angle 4.5 m, maze_two_turns 6.5 m, far_gap 6.5 m, zig_zag 5.5 m.
TEST(ShippedObstacleLayouts, TheLongWayRoundMapsAreReachableBlockedOnTheLineAndTheirGoalsClearOfWalls)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  const MappingConfig mapping;  // the default 8 x 6 m grid of 5 cm cells over the arena
  const PlannerConfig planner_config;
  const GlobalPlanner planner(planner_config);
  // The goal moves by up to 0.1 m in x and in y (TaskConfig::map_start_jitter): up to 0.1 * sqrt(2) m.
  const double jitter = 0.1 * std::sqrt(2.0);
  for (const std::string name : { "dead_end_line", "dead_end_angle", "maze_two_turns", "far_gap", "zig_zag" })
  {
    SCOPED_TRACE(name);
    const ObstacleLayout& layout = library.get(name);
    ASSERT_NE(layout.map(), nullptr);
    const FixedMap& map = *layout.map();
    EXPECT_NO_THROW(checkLayout(layout, kArena, kBody, ReachabilityGrid{}));  // goalReachable among them
    bool line_blocked = false;
    for (const Obstacle& wall : map.obstacles)
    {
      EXPECT_GT(footprintDistance(wall, 0.0, map.goal), 1.0 + jitter);
      // Within the reachability grid's inflation (0.15 m) of the line: the head cannot go straight.
      line_blocked = line_blocked ||
                     pathClearance(wall, PlanePoint{ map.start.x, map.start.y }, map.goal) < ReachabilityGrid{}.inflate;
    }
    EXPECT_TRUE(line_blocked);
    // The map as a prior: a cell is occupied when its centre lies within half a cell of a wall's footprint.
    PriorMap prior{ mapping.columns(), mapping.rows(), {} };
    OccupancyGrid grid(mapping, RangeSensorConfig(), 0.0);
    for (int row = 0; row < prior.rows; ++row)
      for (int column = 0; column < prior.columns; ++column)
      {
        const PlanePoint c = grid.cellCentre({ column, row });
        bool occupied = std::abs(c.x) > kArena.half_x || std::abs(c.y) > kArena.half_y;  // the arena's walls
        for (const Obstacle& wall : map.obstacles)
          occupied = occupied || footprintDistance(wall, 0.0, c) <= mapping.resolution / 2;
        prior.cells.push_back(occupied ? CellState::OCCUPIED : CellState::FREE);
      }
    grid.reset(prior);
    const Plan plan = planner.plan(grid, HeadPose{ map.start.x, map.start.y, map.start.yaw }, map.goal);
    EXPECT_TRUE(plan.found()) << planStatusName(plan.status) << " after " << plan.expansions << " expansions";
    if (plan.found())
    {
      double length = 0.0;
      for (std::size_t i = 1; i < plan.poses.size(); ++i)
        length += std::hypot(plan.poses[i].x - plan.poses[i - 1].x, plan.poses[i].y - plan.poses[i - 1].y);
      const double straight = std::hypot(map.goal.x - map.start.x, map.goal.y - map.start.y);
      std::printf("[ maps ] %-15s plan %.2f m (straight %.2f m), %d expansions\n", name.c_str(), length, straight,
                  plan.expansions);
      EXPECT_GT(length, straight - planner_config.goal_tolerance);  // never shorter than the line
    }
  }
}

TEST(BadObstacleLayouts, AnUnknownLayoutNameListsTheKnownOnes)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(kShippedFile);
  const std::string error = errorOf([&] { library.get("wall_gapp"); });
  expectContains(error, kShippedFile + ": unknown obstacle layout 'wall_gapp': expected one of random_static, "
                                       "random_moving, random_blocking, random_blocking_moving, random_walls_moving, "
                                       "random_long_walls, random_mixed_walls, wall_gap, pegboard, "
                                       "corridor_bend, crossing, dead_end_line, dead_end_angle, maze_two_turns, far_gap, zig_zag");
  expectContains(error, "(did you mean 'wall_gap'?)");
}

// ---- scripts/plot_layout.py --------------------------------------------------------------------------------

TEST(PlotLayoutScript, DrawsEveryMapAndNamesTheMapsForARandomLayout)
{
  const std::string script = std::string(SNAKE_DDQN_SOURCE_DIR) + "/scripts/plot_layout.py";
  const std::string png = testing::TempDir() + "obstacle_maps.png";
  const auto plot = snake_ddqn::test::runProcess({ "/usr/bin/python3", script, "-o", png }, 120.0);
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_GT(std::filesystem::file_size(png), 20000u);  // four panels
  std::remove(png.c_str());
  const auto random = snake_ddqn::test::runProcess({ "/usr/bin/python3", script, "-o", png, "random_static" }, 120.0);
  EXPECT_NE(random.exit_code, 0);
  expectContains(random.err, "'random_static' is not a map of");
  expectContains(random.err, "expected one of wall_gap, pegboard, corridor_bend, crossing, dead_end_line, "
                             "dead_end_angle, maze_two_turns, far_gap, zig_zag");
}
