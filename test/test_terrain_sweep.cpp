// The terrain sweep: the grid's cells are exactly the axes' values over the base terrain, bad sweep files are
// clear errors, and the results and CSV of a small sweep do not depend on the number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/terrain/terrain_sweep.h"

#include "config_test_util.h"

namespace snake_ddqn
{
namespace
{
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;

SweepConfig sweepOf(const std::string& yaml)
{
  return sweepConfigFromYaml(YAML::Load(yaml), "sweep.yaml");
}

TerrainConfig mud()
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  return loadRunConfig(sources).terrains.get("mud");
}

TEST(TerrainSweep, CellsAreEveryCombinationOfTheAxesOverTheBaseTerrain)
{
  const SweepConfig sweep = sweepOf("{base_terrain: mud, axes: {friction: [0.2, 0.8], anisotropy_side: [0.5, 1.0, 2.0]}}");
  EXPECT_EQ(sweep.episodes, 50);
  EXPECT_EQ(sweep.seed, 2021u);
  const TerrainConfig base = mud();
  const std::vector<SweepCell> cells = sweepCells(sweep, base);
  ASSERT_EQ(cells.size(), 6u);
  // The last axis fastest: (0.2, 0.5), (0.2, 1.0), (0.2, 2.0), (0.8, 0.5), ...
  const double expected[6][2] = { { 0.2, 0.5 }, { 0.2, 1.0 }, { 0.2, 2.0 }, { 0.8, 0.5 }, { 0.8, 1.0 }, { 0.8, 2.0 } };
  for (int i = 0; i < 6; ++i)
  {
    SCOPED_TRACE("cell " + std::to_string(i));
    const SweepCell& cell = cells[static_cast<std::size_t>(i)];
    EXPECT_EQ(cell.index, i);
    EXPECT_EQ(cell.terrain.name, "cell_" + std::to_string(i));
    EXPECT_EQ(cell.values, (std::vector<double>{ expected[i][0], expected[i][1] }));
    EXPECT_EQ(cell.terrain.friction, expected[i][0]);
    EXPECT_EQ(cell.terrain.anisotropy_side, expected[i][1]);
    // Everything else is mud's, exactly.
    EXPECT_EQ(cell.terrain.anisotropy_along, base.anisotropy_along);
    EXPECT_EQ(cell.terrain.linear_damping, base.linear_damping);
    EXPECT_EQ(cell.terrain.contact_stiffness, base.contact_stiffness);
    EXPECT_EQ(cell.terrain.contact_damping, base.contact_damping);
    EXPECT_EQ(cell.terrain.restitution, base.restitution);
  }
}

TEST(TerrainSweep, BadSweepFilesAreErrorsNamingTheKeyAndWhatWasExpected)
{
  std::string e = errorOf([] { sweepOf("{axes: {frction: [0.2]}}"); });
  expectContains(e, "unknown terrain parameter 'frction'");
  expectContains(e, "did you mean 'friction'");
  e = errorOf([] { sweepOf("{axes: {friction: []}}"); });
  expectContains(e, "friction");
  expectContains(e, "at least one value");
  expectContains(errorOf([] { sweepOf("{axes: {friction: [0.2, 0.5, 0.2]}}"); }), "each value once");
  expectContains(errorOf([] { sweepOf("{axes: {friction: [0.2, fast]}}"); }), "fast");
  expectContains(errorOf([] { sweepOf("{episodes: 50}"); }), "no axis given");
  expectContains(errorOf([] { sweepOf("{axes: {friction: [0.2]}, episode: 3}"); }), "unknown key 'episode'");
  expectContains(errorOf([] { sweepOf("{axes: {friction: [0.2]}, episodes: 0}"); }), "episodes");
  // More than 10,000 cells.
  std::string many = "[";
  for (int i = 0; i < 101; ++i)
    many += (i ? ", " : "") + std::to_string(0.001 * (i + 1));
  many += "]";
  e = errorOf([&] { sweepOf("{axes: {friction: " + many + ", anisotropy_along: " + many + "}}"); });
  expectContains(e, "at most 10000 cells");
  // A value out of the parameter's range fails as the terrains file would, naming the cell.
  e = errorOf([] { sweepCells(sweepOf("{axes: {friction: [0.5, -1.0]}}"), mud()); });
  expectContains(e, "sweep cell 1 (friction -1");
  expectContains(e, "friction");
  expectContains(e, "[0, 10]");
}

TEST(TerrainSweep, ResultsAndCsvDoNotDependOnTheThreads)
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  const RunConfig run = loadRunConfig(sources);
  const SweepConfig sweep = sweepOf("{base_terrain: default, episodes: 2, axes: {friction: [0.3, 0.8]}}");
  const std::vector<SweepCell> cells = sweepCells(sweep, run.terrains.get("default"));
  const std::vector<SweepPolicy> policies = {
    { "heuristic", [] { return makeBaselinePolicy("heuristic", 3, HeuristicPolicy::kDefaultThresholdDeg); } },
    { "random", [] { return makeBaselinePolicy("random", 3, HeuristicPolicy::kDefaultThresholdDeg); } },
  };
  const auto one = runSweep(sweep, cells, policies, run.task, run.snake, run.gaits, 10, 1);
  const auto two = runSweep(sweep, cells, policies, run.task, run.snake, run.gaits, 10, 2);
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(two.size(), 4u);
  for (std::size_t i = 0; i < one.size(); ++i)
  {
    SCOPED_TRACE("result " + std::to_string(i));
    EXPECT_EQ(one[i].cell, static_cast<int>(i / 2));
    EXPECT_EQ(one[i].policy, i % 2 ? "random" : "heuristic");
    EXPECT_EQ(one[i].summary.episodes, 2);
    EXPECT_LE(one[i].summary.mean_steps, 10.0);
    EXPECT_EQ(sweepCsvRow(cells[i / 2], one[i]), sweepCsvRow(cells[i / 2], two[i]));
  }
  EXPECT_EQ(sweepCsvHeader(sweep), "cell,friction,policy,episodes,successes,failures,efficiency,mean_reward,"
                                   "mean_steps,mean_success_steps");
  const std::string row = sweepCsvRow(cells[1], one[2]);
  EXPECT_EQ(row.rfind("1,0.8,heuristic,2,", 0), 0u) << row;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 9);

  // A policy that cannot be made fails the sweep with its own error.
  const std::vector<SweepPolicy> broken = { { "broken", []() -> std::unique_ptr<Policy> {
                                               throw std::runtime_error("no such policy here");
                                             } } };
  EXPECT_THROW(runSweep(sweep, cells, broken, run.task, run.snake, run.gaits, 10, 2), std::runtime_error);
}

}  // namespace
}  // namespace snake_ddqn
