// The occupancy grid: what the head's range sensor marks on hand-placed boxes (cells computed by hand), how
// a moved obstacle's cells clear, the prior map (in code and from a map_server file), world <-> cell, and
// the navigation config's checks.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/map_file.h"
#include "snake_ddqn/rl/navigation/occupancy_grid.h"
#include "snake_ddqn/sim/snake_world.h"
#include "snake_ddqn/sim/terrain.h"

#include "config_test_util.h"
#include "obstacle_test_util.h"

namespace snake_ddqn
{
namespace
{
using test::box;
using test::errorOf;
using test::expectContains;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
constexpr double kInf = std::numeric_limits<double>::infinity();


/// The default grid shifted by half a cell: cell centres on multiples of 5 cm, so that the head at (0, 0)
/// and the ray straight ahead run along the middle of row 60, not along a cell boundary.
MappingConfig centredMapping()
{
  MappingConfig m;
  m.origin_x = -4.025;
  m.origin_y = -3.025;
  return m;
}

int occupiedCount(const OccupancyGrid& grid)
{
  int n = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
      n += grid.occupied({ column, row }) ? 1 : 0;
  return n;
}

class OccupancyGridWorld : public ::testing::Test
{
protected:
  void SetUp() override
  {
    snake_ = loadSnakeConfig(kConfigDir + "/snake.yaml");
    terrain_ = TerrainLibrary::load(kConfigDir + "/terrains.yaml").get("default");
  }
  HeadPose head(const SnakeWorld& world) const { return { world.headX(), world.headY(), world.headYaw() }; }
  /// The nose: where SnakeWorld's rays start, half a link ahead of the head's centre.
  double noseOffset() const { return snake_.body.link_length / 2; }

  SnakeConfig snake_;
  TerrainConfig terrain_;
  RangeSensorConfig sensor_;  // 121 rays, 3 deg apart all around, 2 m
};

// By hand: the head at (0, 0) heading 0, its nose at (0.05, 0); a 0.3 x 0.4 m box centred at (1.21, 0)
// shows its front face x = 1.06, |y| <= 0.2. Ray 60 + k points at 3k deg and meets that face at
// y = 1.01 tan(3k deg) for |k| <= 3 (0, +-0.0529, +-0.1062, +-0.1600 m); at 12 deg it passes above the box.
// Cells of 5 cm from (-4.025, -3.025): x = 1.06 is column floor(5.085 / 0.05) = 101, and the seven y's are
// rows floor((y + 3.025) / 0.05) = 60, 61 / 59, 62 / 58, 63 / 57: column 101, rows 57-63, nothing else.
TEST_F(OccupancyGridWorld, AHandPlacedBoxMarksTheCellsComputedByHand)
{
  SnakeWorld world(snake_, terrain_);
  world.setObstacles({ box(1.21, 0.0, 0.3, 0.4) });
  world.reset(0.0, 0.0, 0.0);
  OccupancyGrid grid(centredMapping(), sensor_, noseOffset());
  const std::vector<double> ranges = world.rangeScan(sensor_);
  for (int k = -3; k <= 3; ++k)
    ASSERT_LT(ranges[static_cast<std::size_t>(60 + k)], sensor_.range_max) << "ray " << 60 + k;
  ASSERT_EQ(ranges[56], kInf);
  ASSERT_EQ(ranges[64], kInf);
  grid.update(head(world), ranges);

  for (int row = 57; row <= 63; ++row)
  {
    EXPECT_TRUE(grid.occupied({ 101, row })) << "row " << row;
    EXPECT_DOUBLE_EQ(grid.logOdds({ 101, row }), grid.config().hit_log_odds);
  }
  EXPECT_EQ(occupiedCount(grid), 7);
  // Along ray 60 (row 60) from the nose's cell (column floor(4.075 / 0.05) = 81) to the face: free, each
  // cell once (-0.4) however many rays crossed it (all 121 cross the nose's cell).
  for (int column = 81; column <= 100; ++column)
  {
    EXPECT_TRUE(grid.free({ column, 60 })) << "column " << column;
    EXPECT_DOUBLE_EQ(grid.logOdds({ column, 60 }), grid.config().miss_log_odds);
  }
  // Behind the face: never seen.
  EXPECT_TRUE(grid.unknown({ 102, 60 }));
  // The 12 deg ray, which saw nothing, runs free to range_max: (0.05 + 2 cos 12, 2 sin 12) = (2.006, 0.416)
  // is cell (floor(6.031 / 0.05), floor(3.441 / 0.05)) = (120, 68); one cell further out is unknown.
  EXPECT_TRUE(grid.free({ 120, 68 }));
  EXPECT_TRUE(grid.unknown({ 121, 68 }));
}

// The box moves away: the rays that ended on it now run through its old cells, each scan a miss: 0.85,
// 0.45, 0.05 (unknown) and -0.35 (free) after three scans. Where it went it is seen occupied.
TEST_F(OccupancyGridWorld, AMovedObstaclesOldCellsClearAgain)
{
  SnakeWorld world(snake_, terrain_);
  world.setObstacles({ box(1.21, 0.0, 0.3, 0.4) });
  world.reset(0.0, 0.0, 0.0);
  OccupancyGrid grid(centredMapping(), sensor_, noseOffset());
  grid.update(head(world), world.rangeScan(sensor_));
  ASSERT_EQ(occupiedCount(grid), 7);

  // Moved to the left of the head: x in [-0.15, 0.15], its near face at y = 1.0.
  world.setObstacles({ box(0.0, 1.2, 0.3, 0.4) });
  const double expected[] = { 0.45, 0.05, -0.35 };
  for (int scan = 0; scan < 3; ++scan)
  {
    grid.update(head(world), world.rangeScan(sensor_));
    for (int row = 57; row <= 63; ++row)
      EXPECT_NEAR(grid.logOdds({ 101, row }), expected[scan], 1e-12) << "scan " << scan << ", row " << row;
  }
  for (int row = 57; row <= 63; ++row)
    EXPECT_TRUE(grid.free({ 101, row })) << "row " << row;
  // Ray 90 (90 deg) from the nose (0.05, 0) meets the new face at (0.05, 1.0): cell (81, floor(4.025 / 0.05)
  // = 80).
  EXPECT_TRUE(grid.occupied({ 81, 80 }));
}

// An obstacle that moves on its own: a post of 0.1 m radius going from (1.0, 0) to (1.0, 1.5) at 0.5 m/s and
// back. Seen at t = 0 straight ahead; from t = 2 s it is 1 m or more to the left, and the rays straight ahead
// run through its old cells: free after three scans (t = 2, 2.5, 3 s), as computed for the box above.
TEST_F(OccupancyGridWorld, AMovingObstaclesTrailClearsAsItGoes)
{
  SnakeWorld world(snake_, terrain_);
  Obstacle post;
  post.shape = ObstacleShape::CYLINDER;
  post.radius = 0.1;
  post.x = 1.0;
  post.motion = ObstacleMotion::SEGMENT;
  post.to_x = 1.0;
  post.to_y = 1.5;
  post.speed = 0.5;
  world.setObstacles({ post });
  world.reset(0.0, 0.0, 0.0);
  OccupancyGrid grid(centredMapping(), sensor_, noseOffset());
  grid.update(head(world), world.rangeScan(sensor_));
  std::vector<GridCell> seen;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
      if (grid.occupied({ column, row }))
        seen.push_back({ column, row });
  ASSERT_GE(seen.size(), 3u);
  for (const GridCell& c : seen)
  {
    // Its near half, x = 0.9-1.0, |y| <= 0.1 (cell centres within half a cell of it).
    ASSERT_NEAR(grid.cellCentre(c).x, 0.95, 0.05 + 0.025 + 1e-9);
    ASSERT_LE(std::abs(grid.cellCentre(c).y), 0.1 + 0.025 + 1e-9);
  }
  for (const double t : { 2.0, 2.5, 3.0 })
  {
    while (world.time() < t - 1e-9)
      world.step();
    grid.update(head(world), world.rangeScan(sensor_));
  }
  for (const GridCell& c : seen)
    EXPECT_TRUE(grid.free(c)) << "cell (" << c.column << ", " << c.row << ")";
  // Where it is now, at (1.0, 1.5), the rays saw free floor three times (-1.2, clamped to -1.0) before this
  // scan's hit: -1.0 + 0.85 = -0.15, unknown. A cell seen free many times needs a second hit.
  int hit_once = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int column = 0; column < grid.columns(); ++column)
    {
      const PlanePoint c = grid.cellCentre({ column, row });
      if (std::hypot(c.x - 1.0, c.y - 1.5) < 0.15 && std::abs(grid.logOdds({ column, row }) + 0.15) < 1e-12)
        ++hit_once;
    }
  EXPECT_GT(hit_once, 0);
  grid.update(head(world), world.rangeScan(sensor_));
  EXPECT_GT(occupiedCount(grid), 0);  // 0.7
}

// A ray at range_max or beyond marks free only; a NaN is no reading at all.
TEST(OccupancyGrid, ARayWithoutAHitMarksFreeOnly)
{
  MappingConfig m = centredMapping();
  RangeSensorConfig sensor;
  sensor.rays = 3;
  sensor.field_of_view = 90.0;  // rays at -45, 0 and 45 deg
  sensor.range_max = 1.0;
  OccupancyGrid grid(m, sensor, 0.0);
  grid.update({ 0.0, 0.0, 0.0 }, { std::numeric_limits<double>::quiet_NaN(), 1.0, 0.5 });
  EXPECT_EQ(occupiedCount(grid), 1);  // the 45 deg ray's end
  // The middle ray, at range_max, free up to (1.0, 0): cell (floor(5.025 / 0.05) = 100, 60).
  EXPECT_TRUE(grid.free({ 100, 60 }));
  EXPECT_TRUE(grid.unknown({ 101, 60 }));
  // The 45 deg ray ends at (0.354, 0.354): cell (floor(4.379 / 0.05), floor(3.379 / 0.05)) = (87, 67).
  EXPECT_TRUE(grid.occupied({ 87, 67 }));
  // The NaN ray (-45 deg) left its cells alone.
  EXPECT_TRUE(grid.unknown({ 87, 53 }));
  EXPECT_THROW(grid.update({ 0.0, 0.0, 0.0 }, { 1.0, 1.0 }), std::invalid_argument);
  // A head far off the map changes nothing.
  grid.update({ 1e12, 0.0, 0.0 }, { 0.5, 0.5, 0.5 });
  EXPECT_EQ(occupiedCount(grid), 1);
}

TEST(OccupancyGrid, WorldAndCellsConvertBothWays)
{
  MappingConfig m;  // 8 x 6 m from (-4, -3), 5 cm: 160 x 120 cells
  OccupancyGrid grid(m, RangeSensorConfig(), 0.05);
  EXPECT_EQ(grid.columns(), 160);
  EXPECT_EQ(grid.rows(), 120);
  ASSERT_TRUE(grid.cellAt(-4.0, -3.0));
  EXPECT_EQ(*grid.cellAt(-4.0, -3.0), (GridCell{ 0, 0 }));
  EXPECT_EQ(*grid.cellAt(0.01, -0.01), (GridCell{ 80, 59 }));
  EXPECT_EQ(*grid.cellAt(3.999, 2.999), (GridCell{ 159, 119 }));
  EXPECT_FALSE(grid.cellAt(4.0, 0.0));
  EXPECT_FALSE(grid.cellAt(0.0, -3.001));
  EXPECT_NEAR(grid.cellCentre({ 80, 59 }).x, 0.025, 1e-12);
  EXPECT_NEAR(grid.cellCentre({ 80, 59 }).y, -0.025, 1e-12);
  EXPECT_EQ(grid.state({ 160, 0 }), CellState::UNKNOWN);
  EXPECT_EQ(grid.state({ -1, 0 }), CellState::UNKNOWN);
}

TEST(OccupancyGrid, APriorIsLoadedAndResetClearsIt)
{
  MappingConfig m;
  m.origin_x = 0.0;
  m.origin_y = 0.0;
  m.length = 0.4;  // 4 x 3 cells of 0.1 m
  m.width = 0.3;
  m.resolution = 0.1;
  OccupancyGrid grid(m, RangeSensorConfig(), 0.0);
  // The top row first, as it reads.
  grid.reset(priorFromRows({ "#..?",
                             "?#..",
                             "..##" }));
  EXPECT_TRUE(grid.occupied({ 0, 2 }));
  EXPECT_TRUE(grid.free({ 1, 2 }));
  EXPECT_TRUE(grid.unknown({ 3, 2 }));
  EXPECT_TRUE(grid.unknown({ 0, 1 }));
  EXPECT_TRUE(grid.occupied({ 1, 1 }));
  EXPECT_TRUE(grid.free({ 0, 0 }));
  EXPECT_TRUE(grid.occupied({ 3, 0 }));
  EXPECT_DOUBLE_EQ(grid.logOdds({ 3, 0 }), m.max_log_odds);
  EXPECT_DOUBLE_EQ(grid.logOdds({ 0, 0 }), m.min_log_odds);
  grid.reset();
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 4; ++column)
      EXPECT_TRUE(grid.unknown({ column, row }));
  EXPECT_THROW(grid.reset(priorFromRows({ "##", ".." })), std::invalid_argument);
  EXPECT_THROW(priorFromRows({ "#.", "x." }), std::invalid_argument);
  EXPECT_THROW(priorFromRows({ "#.", "." }), std::invalid_argument);
}

// ---- a map file -------------------------------------------------------------------------------------

class MapFile : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() / ("snake_ddqn_map_file_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// map_server's pair: `yaml` as map.yaml, and map.pgm of `rows` (top row first) as an 8-bit P5 image.
  std::string write(const std::string& yaml, const std::vector<std::vector<unsigned char>>& rows)
  {
    std::ofstream pgm(dir_ / "map.pgm", std::ios::binary);
    pgm << "P5\n# made by hand\n" << rows.front().size() << " " << rows.size() << "\n255\n";
    for (const auto& row : rows)
      pgm.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
    std::ofstream(dir_ / "map.yaml") << yaml;
    return (dir_ / "map.yaml").string();
  }

  std::filesystem::path dir_;
};

// map_server's convention: 0 (black) occupied, 254 (white) free, 205 (grey) unknown.
TEST_F(MapFile, AMapServerFileIsResampledOntoTheGrid)
{
  const std::string path = write("image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
                                 { { 0, 254, 205 },      // y 0.1-0.2
                                   { 254, 254, 0 } });  // y 0.0-0.1
  MappingConfig m;
  m.resolution = 0.1;
  m.origin_x = 0.0;
  m.origin_y = 0.0;
  m.length = 0.4;  // one column more than the image: unknown
  m.width = 0.2;
  const PriorMap prior = loadMapFile(path, m);
  OccupancyGrid grid(m, RangeSensorConfig(), 0.0);
  grid.reset(prior);
  EXPECT_TRUE(grid.free({ 0, 0 }));
  EXPECT_TRUE(grid.free({ 1, 0 }));
  EXPECT_TRUE(grid.occupied({ 2, 0 }));
  EXPECT_TRUE(grid.occupied({ 0, 1 }));
  EXPECT_TRUE(grid.free({ 1, 1 }));
  EXPECT_TRUE(grid.unknown({ 2, 1 }));
  EXPECT_TRUE(grid.unknown({ 3, 0 }));
  // A finer grid shifted by half a pixel: each cell takes the pixel under its centre.
  MappingConfig fine = m;
  fine.resolution = 0.05;
  fine.origin_x = 0.05;
  const PriorMap resampled = loadMapFile(path, fine);
  ASSERT_EQ(resampled.columns, 8);
  // Cell (2, 0): centre (0.175, 0.025), the pixel of x 0.1-0.2 in the bottom row: free. Cell (3, 0): centre
  // (0.225, 0.025), x 0.2-0.3: occupied.
  EXPECT_EQ(resampled.cells[2], CellState::FREE);
  EXPECT_EQ(resampled.cells[3], CellState::OCCUPIED);
}

TEST_F(MapFile, ABadMapFileIsRefusedNamingTheKey)
{
  const std::vector<std::vector<unsigned char>> pixels = { { 0, 254 } };
  MappingConfig m;
  auto error = [&](const std::string& yaml) { return errorOf([&] { loadMapFile(write(yaml, pixels), m); }); };
  expectContains(error("image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.5]\n"),
                 "key 'origin': value '[0.0, 0.0, 0.5]' is invalid: expected a yaw of 0");
  expectContains(error("resolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"), "key 'image': value '<absent>'");
  expectContains(error("image: map.pgm\nresolution: -0.1\norigin: [0.0, 0.0, 0.0]\n"), "key 'resolution'");
  expectContains(error("image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nmode: scale\n"), "key 'mode'");
  expectContains(error("image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nfree_thresh: 0.7\n"),
                 "key 'free_thresh': value '0.7' is invalid: expected below occupied_thresh");
  expectContains(error("image: nothing.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"),
                 "nothing.pgm: the map image cannot be read");
  std::ofstream(dir_ / "text.pgm") << "P2\n2 1\n255\n0 254\n";
  expectContains(error("image: text.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"),
                 "text.pgm: expected an 8-bit binary PGM");
  std::ofstream(dir_ / "short.pgm", std::ios::binary) << "P5\n4 4\n255\n" << std::string(3, '\0');
  expectContains(error("image: short.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"),
                 "short.pgm: the map image is truncated");
}

// ---- the navigation config --------------------------------------------------------------------------

NavigationConfig fromText(const std::string& text)
{
  return navigationConfigFromYaml(parseYamlText(text, "nav.yaml"), "nav.yaml");
}

TEST(NavigationConfig, TheShippedFileAndItsValuesInEffectReadBack)
{
  const NavigationConfig shipped = loadNavigationConfig(kConfigDir + "/navigation.yaml");
  const NavigationConfig defaults;
  EXPECT_EQ(shipped.mapping.resolution, defaults.mapping.resolution);
  EXPECT_EQ(shipped.planner.turn_radius, defaults.planner.turn_radius);
  const NavigationConfig again = navigationConfigFromYaml(navigationConfigToYaml(shipped), "in effect");
  EXPECT_EQ(again.mapping.free_log_odds, shipped.mapping.free_log_odds);
  EXPECT_EQ(again.planner.max_expansions, shipped.planner.max_expansions);
  EXPECT_EQ(again.planner.lookahead, shipped.planner.lookahead);
}

TEST(NavigationConfig, AWrongValueIsRefusedNamingTheKey)
{
  auto error = [](const std::string& text) { return errorOf([&] { fromText(text); }); };
  std::string e = error("mapping: {resolution: 0.0}");
  expectContains(e, "nav.yaml: mapping: key 'resolution': value '0.0' is invalid: expected a number in");
  e = error("mapping: {miss_log_odds: 0.4}");
  expectContains(e, "key 'miss_log_odds': value '0.4'");
  e = error("mapping: {free_log_odds: -1.5}");  // below min_log_odds -1.0
  expectContains(e, "nav.yaml: mapping: key 'free_log_odds': value '-1.5' is invalid: expected in (min_log_odds, 0)");
  e = error("mapping: {occupied_log_odds: 2.5}");  // above max_log_odds 2.0
  expectContains(e, "key 'occupied_log_odds': value '2.5'");
  e = error("mapping: {resolution: 0.001, length: 100.0, width: 100.0}");  // 1e10 cells
  expectContains(e, "key 'resolution': value '0.001' is invalid: expected a cell large enough");
  e = error("planner: {turn_radius: -0.75}");
  expectContains(e, "nav.yaml: planner: key 'turn_radius': value '-0.75' is invalid");
  e = error("planner: {heading_bins: 2}");
  expectContains(e, "key 'heading_bins': value '2' is invalid: expected an integer in [4, 3600]");
  e = error("planner: {step_length: 0.1}");  // not beyond a 0.1 m bin's diagonal
  expectContains(e, "nav.yaml: planner: key 'step_length': value '0.1' is invalid: expected longer than");
  e = error("planner: {turn_radiu: 0.75}");
  expectContains(e, "turn_radiu");
  expectContains(e, "turn_radius");
  e = error("planer: {}");
  expectContains(e, "planer");
  // Programmatic values are checked by the same tables.
  MappingConfig m;
  m.hit_log_odds = -1.0;
  expectContains(errorOf([&] { OccupancyGrid(m, RangeSensorConfig(), 0.0); }), "mapping: key 'hit_log_odds'");
}

}  // namespace
}  // namespace snake_ddqn
