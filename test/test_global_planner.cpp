// The global planner on hand-made maps: around a dead end, never through occupied or grown cells, no turn
// tighter than the turning circle, a new wall, determinism, "no path", the expansion bound; round a U that
// the sensor mapped in the Bullet world; the lookahead point; and a figure of expansions and time on
// hand-made maps up to a maze (printed, not asserted).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/global_planner.h"
#include "snake_ddqn/sim/snake_world.h"
#include "snake_ddqn/sim/terrain.h"

#include "obstacle_test_util.h"

namespace snake_ddqn
{
namespace
{
/// A map of 0.1 m cells: the picture `rows` (top row first, '#' occupied, '.' free, '?' unknown) with its
/// lower-left corner at (0, 0); with `scale` 2 each picture cell is 2 x 2 cells of 0.05 m (the default).
OccupancyGrid mapOf(const std::vector<std::string>& rows, int scale = 1)
{
  std::vector<std::string> scaled;
  for (const std::string& row : rows)
  {
    std::string line;
    for (const char c : row)
      line.append(static_cast<std::size_t>(scale), c);
    scaled.insert(scaled.end(), static_cast<std::size_t>(scale), line);
  }
  const PriorMap prior = priorFromRows(scaled);
  MappingConfig m;
  m.resolution = 0.1 / scale;
  m.origin_x = 0.0;
  m.origin_y = 0.0;
  m.length = prior.columns * m.resolution;
  m.width = prior.rows * m.resolution;
  OccupancyGrid grid(m, RangeSensorConfig(), 0.0);
  grid.reset(prior);
  return grid;
}

/// A free map of 0.1 m cells, 6 x 4 m unless told.
std::vector<std::string> openField(int columns = 60, int rows = 40)
{
  return std::vector<std::string>(static_cast<std::size_t>(rows), std::string(static_cast<std::size_t>(columns), '.'));
}

/// Walls as boxes of cells [column0, column1] x [row0, row1] (rows from the bottom, as GridCell counts).
void wall(std::vector<std::string>& rows, int column0, int column1, int row0, int row1)
{
  for (int row = row0; row <= row1; ++row)
    for (int column = column0; column <= column1; ++column)
      rows[rows.size() - 1 - static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] = '#';
}

/// A dead end on the line from (1, 2) to (5, 2), open towards the start: a U of 0.1 m walls, its arms
/// along x from 2.5 to 3.6 m at y = 1.3 and 2.7 (rows 13 and 27), its bottom at x = 3.6 (column 36).
std::vector<std::string> deadEnd()
{
  std::vector<std::string> rows = openField();
  wall(rows, 25, 36, 13, 13);
  wall(rows, 25, 36, 27, 27);
  wall(rows, 36, 36, 13, 27);
  return rows;
}

/// The radius [m] of the circle through two consecutive poses that is tangent to both headings (the arc
/// the snake would drive between them); +infinity for a straight.
double arcRadius(const PathPose& a, const PathPose& b)
{
  const double turn = std::abs(std::remainder(b.yaw - a.yaw, 2.0 * M_PI));
  const double chord = std::hypot(b.x - a.x, b.y - a.y);
  return turn == 0.0 ? std::numeric_limits<double>::infinity() : chord / (2.0 * std::sin(turn / 2.0));
}

/// Every pose of `plan` in a cell the planner may use (not occupied, not grown), every turn at least
/// turn_radius, consecutive poses at most a cell apart and heading along the way they go.
void expectFollowable(const Plan& plan, const OccupancyGrid& grid, const PlannerConfig& config)
{
  ASSERT_TRUE(plan.found()) << planStatusName(plan.status);
  ASSERT_GE(plan.poses.size(), 2u);
  // Grown cells computed here, independently: within inflation + half a cell of an occupied cell's centre.
  std::vector<PlanePoint> occupied;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
      if (grid.occupied({ column, row }))
        occupied.push_back(grid.cellCentre({ column, row }));
  const double reach = config.inflation() + grid.config().resolution / 2;
  for (std::size_t i = 0; i < plan.poses.size(); ++i)
  {
    const PathPose& p = plan.poses[i];
    const auto cell = grid.cellAt(p.x, p.y);
    ASSERT_TRUE(cell) << "pose " << i << " off the map";
    const PlanePoint centre = grid.cellCentre(*cell);
    for (const PlanePoint& o : occupied)
      ASSERT_GT(std::hypot(centre.x - o.x, centre.y - o.y), reach + 1e-9)
          << "pose " << i << " (" << p.x << ", " << p.y << ") in a grown cell of (" << o.x << ", " << o.y << ")";
    if (i == 0)
      continue;
    const PathPose& q = plan.poses[i - 1];
    EXPECT_GE(arcRadius(q, p), config.turn_radius - 1e-9) << "poses " << i - 1 << " to " << i;
    EXPECT_LE(std::hypot(p.x - q.x, p.y - q.y), grid.config().resolution + 1e-9);
    // Forwards: the step lies within half the turn of the heading (no reverse).
    const double direction = std::atan2(p.y - q.y, p.x - q.x);
    const double turn = std::abs(std::remainder(p.yaw - q.yaw, 2.0 * M_PI));
    EXPECT_LE(std::abs(std::remainder(direction - q.yaw, 2.0 * M_PI)), 0.5 * turn + 1e-6) << "pose " << i;
  }
}

double pathLength(const Plan& plan)
{
  double length = 0.0;
  for (std::size_t i = 1; i < plan.poses.size(); ++i)
    length += std::hypot(plan.poses[i].x - plan.poses[i - 1].x, plan.poses[i].y - plan.poses[i - 1].y);
  return length;
}

TEST(GlobalPlanner, OnAnOpenMapItGoesStraight)
{
  const OccupancyGrid grid = mapOf(openField());
  const PlannerConfig config;
  const Plan plan = GlobalPlanner(config).plan(grid, { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  expectFollowable(plan, grid, config);
  const PathPose& end = plan.poses.back();
  EXPECT_LE(std::hypot(end.x - 5.0, end.y - 2.0), config.goal_tolerance);
  // 4 m minus the tolerance, in whole primitives: 16 straights of 0.25 m (the last ends at x = 5.0).
  EXPECT_NEAR(pathLength(plan), 4.0, 1e-9);
  for (const PathPose& p : plan.poses)
    EXPECT_NEAR(p.y, 2.0, 1e-12);
}

TEST(GlobalPlanner, UnknownCellsArePassable)
{
  const OccupancyGrid grid = mapOf(std::vector<std::string>(40, std::string(60, '?')));
  const PlannerConfig config;
  const Plan plan = GlobalPlanner(config).plan(grid, { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  expectFollowable(plan, grid, config);
  EXPECT_NEAR(pathLength(plan), 4.0, 1e-9);
}

// The U opens towards the start: the plan leaves the line before the arms and goes round the outside.
TEST(GlobalPlanner, FindsAWayAroundADeadEnd)
{
  const OccupancyGrid grid = mapOf(deadEnd());
  const PlannerConfig config;
  const Plan plan = GlobalPlanner(config).plan(grid, { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  expectFollowable(plan, grid, config);
  EXPECT_LE(std::hypot(plan.poses.back().x - 5.0, plan.poses.back().y - 2.0), config.goal_tolerance);
  // Round an arm: somewhere beyond y = 2.7 + 0.18 or below 1.3 - 0.18 while passing the U's x range.
  bool outside = false;
  for (const PathPose& p : plan.poses)
    if (p.x > 2.5 && p.x < 3.6 && (p.y > 2.88 || p.y < 1.12))
      outside = true;
  EXPECT_TRUE(outside);
  std::printf("[ figure   ] dead end: %d expansions, a %.2f m plan of %zu poses\n", plan.expansions,
              pathLength(plan), plan.poses.size());
}

TEST(GlobalPlanner, TheSameInputsGiveTheSamePlanBitForBit)
{
  const OccupancyGrid grid = mapOf(deadEnd());
  const PlannerConfig config;
  const Plan first = GlobalPlanner(config).plan(grid, { 1.0, 2.0, 0.3 }, { 5.0, 2.2 });
  const GlobalPlanner planner(config);
  planner.plan(grid, { 4.0, 1.0, 2.0 }, { 1.0, 3.0 });  // another plan in between changes nothing
  const Plan second = planner.plan(grid, { 1.0, 2.0, 0.3 }, { 5.0, 2.2 });
  ASSERT_TRUE(first.found());
  EXPECT_EQ(first.expansions, second.expansions);
  ASSERT_EQ(first.poses.size(), second.poses.size());
  for (std::size_t i = 0; i < first.poses.size(); ++i)
    EXPECT_EQ(first.poses[i], second.poses[i]) << "pose " << i;  // exact ==, not near
}

// A wall appears across the first plan: the new plan goes round it.
TEST(GlobalPlanner, ReplansAroundANewWall)
{
  std::vector<std::string> rows = openField();
  const PlannerConfig config;
  const GlobalPlanner planner(config);
  const Plan before = planner.plan(mapOf(rows), { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  ASSERT_TRUE(before.found());
  wall(rows, 30, 30, 8, 32);  // x = 3.0-3.1 m, y = 0.8-3.3 m
  const OccupancyGrid walled = mapOf(rows);
  const Plan after = planner.plan(walled, { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  expectFollowable(after, walled, config);
  EXPECT_GT(pathLength(after), pathLength(before) + 0.5);
  // Round one end of the wall, at least the inflation (0.18 m) beyond it.
  bool round = false;
  for (const PathPose& p : after.poses)
    round = round || (p.x > 2.9 && p.x < 3.2 && (p.y > 3.3 + 0.18 || p.y < 0.8 - 0.18));
  EXPECT_TRUE(round);
}

// The grown band around a wall: a gap of 0.3 m between two walls is narrower than twice the inflation
// (0.36 m) plus a cell: closed; a 0.8 m gap is open.
TEST(GlobalPlanner, GrowsObstaclesByTheHalfWidthAndSway)
{
  const PlannerConfig config;
  const GlobalPlanner planner(config);
  for (const auto& [gap_rows, open] : { std::pair<int, bool>{ 3, false }, std::pair<int, bool>{ 8, true } })
  {
    std::vector<std::string> rows = openField();
    // A wall across the map at x = 3.0 with a gap of `gap_rows` cells from y = 1.8.
    wall(rows, 30, 30, 0, 17);
    wall(rows, 30, 30, 18 + gap_rows, 39);
    const OccupancyGrid grid = mapOf(rows);
    const Plan plan = planner.plan(grid, { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
    EXPECT_EQ(plan.found(), open) << gap_rows << " cells";
    if (open)
      expectFollowable(plan, grid, config);
    else
      EXPECT_EQ(plan.status, PlanStatus::NO_PATH);
  }
}

TEST(GlobalPlanner, AnEnclosedGoalHasNoPath)
{
  std::vector<std::string> rows = openField();
  // A closed box around the goal (5, 2), its inside free.
  wall(rows, 43, 57, 12, 12);
  wall(rows, 43, 57, 28, 28);
  wall(rows, 43, 43, 12, 28);
  wall(rows, 57, 57, 12, 28);
  const Plan plan = GlobalPlanner(PlannerConfig()).plan(mapOf(rows), { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  EXPECT_EQ(plan.status, PlanStatus::NO_PATH);
  EXPECT_TRUE(plan.poses.empty());
  EXPECT_TRUE(plan.grid_path.empty());  // the grid does not lead there either
  EXPECT_EQ(plan.expansions, 0);  // proved by the grid distance before any search
  // A goal in a wall, and a head off the map: no path either.
  wall(rows, 10, 12, 5, 7);
  EXPECT_EQ(GlobalPlanner(PlannerConfig()).plan(mapOf(rows), { 1.0, 2.0, 0.0 }, { 1.1, 0.6 }).status,
            PlanStatus::NO_PATH);
  EXPECT_EQ(GlobalPlanner(PlannerConfig()).plan(mapOf(rows), { -1.0, 2.0, 0.0 }, { 3.0, 2.0 }).status,
            PlanStatus::NO_PATH);
}

/// Every pose of a grid path in a cell the planner leaves open but the first (the head's, open too here),
/// steps of at most a diagonal between cell centres, from `head` to the goal region.
void expectGridPath(const Plan& plan, const OccupancyGrid& grid, const PlannerConfig& config, const PlanePoint& head,
                    const PlanePoint& goal)
{
  ASSERT_FALSE(plan.found());
  ASSERT_GE(plan.grid_path.size(), 2u);
  EXPECT_TRUE(plan.poses.empty());
  EXPECT_EQ(plan.grid_path.front().x, head.x);
  EXPECT_EQ(plan.grid_path.front().y, head.y);
  const std::vector<bool> blocked = GlobalPlanner(config).blockedCells(grid);
  const double cell = grid.config().resolution;
  for (std::size_t i = 1; i < plan.grid_path.size(); ++i)
  {
    const PathPose& p = plan.grid_path[i];
    const GridCell c = *grid.cellAt(p.x, p.y);
    EXPECT_FALSE(blocked[static_cast<std::size_t>(c.row * grid.columns() + c.column)]) << "pose " << i;
    const PathPose& q = plan.grid_path[i - 1];
    // A diagonal at most from cell centre to cell centre; the first step starts at the head, anywhere in its cell.
    EXPECT_LE(std::hypot(p.x - q.x, p.y - q.y), (i == 1 ? 1.5 : 1.0) * std::sqrt(2.0) * cell + 1e-9) << "pose " << i;
    EXPECT_NEAR(p.yaw, std::atan2(p.y - q.y, p.x - q.x), 1e-12) << "pose " << i;
  }
  // The last cell's centre within goal_tolerance of the goal (the goal region's definition).
  const PathPose& end = plan.grid_path.back();
  EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), config.goal_tolerance + 1e-9);
}

// Inside the U, 0.3 m past its mouth and facing its bottom: the open band between the grown arms (about
// 0.9 m) is narrower than the turning circle (1.5 m), so no plan turns round, though the grid distance sees
// the way out. The search proves it by expanding every state it can reach; the grid path leads back out of
// the mouth (x < 2.5 m) and round an arm.
TEST(GlobalPlanner, ADeadEndEnteredTooDeepHasNoPlanButAGridPathOut)
{
  const OccupancyGrid grid = mapOf(deadEnd());
  const PlannerConfig config;
  const Plan plan = GlobalPlanner(config).plan(grid, { 2.8, 2.0, 0.0 }, { 5.0, 2.0 });
  EXPECT_EQ(plan.status, PlanStatus::NO_PATH);
  EXPECT_GT(plan.expansions, 0);
  expectGridPath(plan, grid, config, { 2.8, 2.0 }, { 5.0, 2.0 });
  double leftmost = 2.8;
  for (const PathPose& p : plan.grid_path)
    leftmost = std::min(leftmost, p.x);
  EXPECT_LT(leftmost, 2.5);
  EXPECT_GT(std::abs(plan.grid_path[1].yaw), M_PI / 2);  // its first step goes back, towards the mouth
  std::printf("[ figure   ] inside the dead end: no path after %d expansions\n", plan.expansions);
}

/// A room whose door (0.6 m) the grid distance passes but no arc does: 0.5 m behind the door a baffle
/// stands across the way, and the snake cannot turn 90 deg in the 0.5 m between them. The 8 x 6 m map,
/// the room at x = 5-7 m, y = 1.4-4.6 m, its door in the left wall at y = 2.7-3.3 m.
std::vector<std::string> kinematicTrap()
{
  std::vector<std::string> rows = openField(80, 60);
  wall(rows, 50, 50, 15, 26);  // the left wall, below the door
  wall(rows, 50, 50, 33, 45);  // ... and above it
  wall(rows, 70, 70, 14, 45);  // the right wall
  wall(rows, 50, 70, 14, 14);  // bottom
  wall(rows, 50, 70, 45, 45);  // top
  wall(rows, 56, 56, 24, 35);  // the baffle, x = 5.6-5.7 m, y = 2.4-3.6 m
  return rows;
}

// The trap is the search's worst case: it would expand every state the map lets it reach (93,178 on this
// 8 x 6 m map, about 70 ms) before it could say "no path"; max_expansions ends it at 20,000.
TEST(GlobalPlanner, AKinematicTrapEndsAtTheExpansionBound)
{
  const OccupancyGrid grid = mapOf(kinematicTrap(), 2);
  const PlannerConfig config;
  const auto t0 = std::chrono::steady_clock::now();
  const Plan plan = GlobalPlanner(config).plan(grid, { 1.0, 3.0, 0.0 }, { 6.5, 3.0 });
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(plan.status, PlanStatus::EXPANSION_LIMIT);
  EXPECT_EQ(plan.expansions, config.max_expansions);
  expectGridPath(plan, grid, config, { 1.0, 3.0 }, { 6.5, 3.0 });  // through the door the grid passes
  std::printf("[ figure   ] kinematic trap: %s after %d expansions, %.1f ms\n", planStatusName(plan.status),
              plan.expansions, ms);
}

// The dead end takes 100-odd expansions: with a bound of 10 the search stops there, without a plan.
TEST(GlobalPlanner, TheExpansionBoundEndsTheSearch)
{
  PlannerConfig config;
  config.max_expansions = 10;
  const Plan plan = GlobalPlanner(config).plan(mapOf(deadEnd()), { 1.0, 2.0, 0.0 }, { 5.0, 2.0 });
  EXPECT_EQ(plan.status, PlanStatus::EXPANSION_LIMIT);
  EXPECT_EQ(plan.expansions, 10);
  EXPECT_TRUE(plan.poses.empty());
}

// A head inside the grown band (0.15 m from a wall) may leave it, never into the wall.
TEST(GlobalPlanner, AHeadInTheGrownBandMayLeaveIt)
{
  std::vector<std::string> rows = openField();
  wall(rows, 0, 59, 22, 22);  // y = 2.2-2.3 m
  const OccupancyGrid grid = mapOf(rows);
  const PlannerConfig config;
  const GlobalPlanner planner(config);
  ASSERT_TRUE(planner.blockedCells(grid)[static_cast<std::size_t>(20 * 60 + 10)]);  // the head's cell (1.05, 2.05)
  const Plan plan = planner.plan(grid, { 1.05, 2.05, 0.0 }, { 5.0, 1.0 });
  ASSERT_TRUE(plan.found()) << planStatusName(plan.status);
  for (const PathPose& p : plan.poses)
    EXPECT_FALSE(grid.occupied(*grid.cellAt(p.x, p.y)));
}

// The pieces together: the head's scan of a U in the Bullet world (open towards it, 0.95 m ahead of the nose,
// its bottom 1.53 m ahead: the rays that meet it are within range_max) maps it on the default grid, and the
// plan leaves the line to go round it.
TEST(GlobalPlanner, GoesRoundAUThatTheSensorHasSeen)
{
  const std::string config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  const SnakeConfig snake = loadSnakeConfig(config_dir + "/snake.yaml");
  SnakeWorld world(snake, TerrainLibrary::load(config_dir + "/terrains.yaml").get("default"));
  using test::box;
  // Arms from x = -1.0 to -0.32 at y = +-0.75, the bottom at x = -0.42 to -0.32.
  world.setObstacles({ box(-0.66, 0.75, 0.68, 0.1), box(-0.66, -0.75, 0.68, 0.1), box(-0.37, 0.0, 0.1, 1.6) });
  world.reset(-2.0, 0.0, 0.0);
  const RangeSensorConfig sensor;
  OccupancyGrid grid(MappingConfig(), sensor, snake.body.link_length / 2);
  const HeadPose head{ world.headX(), world.headY(), world.headYaw() };
  grid.update(head, world.rangeScan(sensor));
  // The bottom's face, x = -0.42, in column floor(3.58 / 0.05) = 71 (centre -0.425): 17 rays meet it
  // (|bearing| < atan(0.7 / 1.53) = 24.6 deg), 8 cm apart.
  int bottom = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
    {
      const PlanePoint c = grid.cellCentre({ column, row });
      bottom += grid.occupied({ column, row }) && std::abs(c.x + 0.425) < 0.01 && std::abs(c.y) < 0.7 ? 1 : 0;
    }
  ASSERT_EQ(bottom, 17);

  const PlannerConfig config;
  const Plan plan = GlobalPlanner(config).plan(grid, head, { 2.0, 0.0 });
  expectFollowable(plan, grid, config);
  double widest = 0.0;
  for (const PathPose& p : plan.poses)
    if (p.x > -1.0 && p.x < -0.32)
      widest = std::max(widest, std::abs(p.y));
  EXPECT_GT(widest, 0.8 + config.inflation());  // beside an arm, outside it
  std::printf("[ figure   ] the U seen by the sensor: %d expansions, a %.2f m plan\n", plan.expansions,
              pathLength(plan));
}

// ---- the lookahead point ----------------------------------------------------------------------------

TEST(LookaheadPoint, OnAStraightPath)
{
  const std::vector<PathPose> path = { { 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 }, { 2.0, 0.0, 0.0 }, { 3.0, 0.0, 0.0 } };
  // The head 0.2 m beside the path at x = 0.5: nearest point (0.5, 0), 1 m on (1.5, 0).
  const PlanePoint p = lookaheadPoint(path, { 0.5, 0.2 }, 1.0);
  EXPECT_NEAR(p.x, 1.5, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  // Less than the distance left: the end.
  const PlanePoint end = lookaheadPoint(path, { 2.5, -0.1 }, 1.0);
  EXPECT_NEAR(end.x, 3.0, 1e-12);
  EXPECT_NEAR(end.y, 0.0, 1e-12);
  // Before the start: from the start.
  EXPECT_NEAR(lookaheadPoint(path, { -1.0, 0.0 }, 0.25).x, 0.25, 1e-12);
  EXPECT_NEAR(lookaheadPoint(path, { 0.5, 0.0 }, 0.0).x, 0.5, 1e-12);
}

TEST(LookaheadPoint, RoundTheCornerOfAnLPath)
{
  // Along x to (2, 0), then along y to (2, 2).
  const std::vector<PathPose> path = { { 0.0, 0.0, 0.0 }, { 2.0, 0.0, 0.0 }, { 2.0, 2.0, M_PI / 2 } };
  // From (1.6, 0): 0.4 m to the corner, then 0.6 m up.
  const PlanePoint p = lookaheadPoint(path, { 1.6, -0.05 }, 1.0);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 0.6, 1e-12);
  // The head near the second leg: nearest point (2, 1).
  const PlanePoint q = lookaheadPoint(path, { 2.3, 1.0 }, 0.5);
  EXPECT_NEAR(q.x, 2.0, 1e-12);
  EXPECT_NEAR(q.y, 1.5, 1e-12);
  EXPECT_THROW(lookaheadPoint({}, { 0.0, 0.0 }, 1.0), std::invalid_argument);
  EXPECT_THROW(lookaheadPoint(path, { 0.0, 0.0 }, -1.0), std::invalid_argument);
}

// ---- the figure -------------------------------------------------------------------------------------

/// A maze of three turns in an 8 x 6 m map: from (1, 1) heading north up the first corridor, over the top of
/// a wall at x = 2.5 (open above y = 4), down the second corridor, under a wall at x = 5 (open below y = 2)
/// and up the third to (6.5, 5): two half turns and a quarter.
std::vector<std::string> maze()
{
  std::vector<std::string> rows = openField(80, 60);
  wall(rows, 25, 25, 0, 39);   // x = 2.5-2.6 m, y = 0-4 m
  wall(rows, 50, 50, 20, 59);  // x = 5.0-5.1 m, y = 2-6 m
  return rows;
}

TEST(GlobalPlannerFigure, ExpansionsAndTimeOnAMaze)
{
  const PlannerConfig config;
  const GlobalPlanner planner(config);
  struct Case
  {
    const char* name;
    std::vector<std::string> rows;
    HeadPose head;
    PlanePoint goal;
  };
  const std::vector<Case> cases = {
    { "open 6 x 4 m", openField(), { 0.6, 0.6, 0.0 }, { 5.4, 3.4 } },
    { "dead end", deadEnd(), { 1.0, 2.0, 0.0 }, { 5.0, 2.0 } },
    { "maze 8 x 6 m", maze(), { 1.0, 1.0, M_PI / 2 }, { 6.5, 5.0 } },
  };
  // The default map's cells (0.05 m); the search's bins are the planner's defaults.
  for (const Case& c : cases)
  {
    const OccupancyGrid grid = mapOf(c.rows, 2);
    // The fastest of 20 plans: the machine's other load only ever adds time.
    constexpr int kRepeats = 20;
    Plan plan;
    double ms = 1e9;
    for (int i = 0; i < kRepeats; ++i)
    {
      const auto t0 = std::chrono::steady_clock::now();
      plan = planner.plan(grid, c.head, c.goal);
      ms = std::min(ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    expectFollowable(plan, grid, config);
    std::printf("[ figure   ] %-14s %6d expansions, %5.2f ms per plan (fastest of %d), a %.2f m plan\n", c.name,
                plan.expansions, ms, kRepeats, pathLength(plan));
  }
  // The map's share: one scan of the default sensor (121 rays), every ray ending 1.5 m out, on the default
  // 8 x 6 m grid.
  OccupancyGrid grid(MappingConfig(), RangeSensorConfig(), 0.05);
  const std::vector<double> ranges(121, 1.5);
  double ms = 1e9;
  for (int i = 0; i < 20; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    grid.update({ 0.0, 0.0, 0.0 }, ranges);
    ms = std::min(ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("[ figure   ] map update, 121 rays of 1.5 m: %.3f ms (fastest of 20)\n", ms);
}

}  // namespace
}  // namespace snake_ddqn
