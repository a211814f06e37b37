// Domain randomisation of the training terrain: ranges read and checked, every episode's terrain drawn
// from its seed inside the ranges, the task's starts and goals untouched, the run config's section.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "config_test_util.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/terrain/terrain_randomisation.h"

namespace snake_ddqn
{
namespace
{
using test::errorOf;
using test::expectContains;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

TerrainRandomisation parse(const std::string& yaml)
{
  return terrainRandomisationFromYaml(parseYamlText(yaml, "ranges.yaml"), "ranges.yaml");
}

TerrainConfig defaultTerrain()
{
  return TerrainLibrary::load(kConfigDir + "/terrains.yaml").get("default");
}

TEST(TerrainRandomisation, RangesAreInTheTerrainParametersOrderWhateverTheFilesOrder)
{
  // The ROS parameter server sorts a mapping's keys: the draws must not depend on the order in the file.
  const TerrainRandomisation r = parse("ranges:\n  anisotropy_side: [0.5, 1.0]\n  friction: [0.3, 0.8]\n");
  ASSERT_EQ(r.ranges.size(), 2u);
  EXPECT_EQ(r.ranges[0].parameter, "friction");
  EXPECT_EQ(r.ranges[1].parameter, "anisotropy_side");
  EXPECT_EQ(r.ranges[1].min, 0.5);
  EXPECT_EQ(r.ranges[1].max, 1.0);
  const TerrainRandomisation swapped = parse("ranges:\n  friction: [0.3, 0.8]\n  anisotropy_side: [0.5, 1.0]\n");
  for (std::uint64_t seed : { 1u, 2u, 3u })
    EXPECT_EQ(terrainParameterValues(drawTerrain(r, defaultTerrain(), seed)),
              terrainParameterValues(drawTerrain(swapped, defaultTerrain(), seed)));
  EXPECT_TRUE(r.enabled());
  EXPECT_FALSE(terrainRandomisationFromYaml(YAML::Node(), "none").enabled());
  EXPECT_FALSE(parse("ranges: {}\n").enabled());
}

TEST(TerrainRandomisation, BadRangesAreClearErrors)
{
  std::string e = errorOf([] { parse("ranges:\n  frction: [0.3, 0.8]\n"); });
  expectContains(e, "unknown terrain parameter 'frction'");
  expectContains(e, "did you mean 'friction'");
  e = errorOf([] { parse("ranges:\n  friction: [0.8, 0.3]\n"); });
  expectContains(e, "key 'friction': value '[0.8, 0.3]' is invalid: expected [min, max] with min <= max");
  e = errorOf([] { parse("ranges:\n  friction: [0.3]\n"); });
  expectContains(e, "'friction'");
  e = errorOf([] { parse("ranges:\n  friction: 0.3\n"); });
  expectContains(e, "'friction'");
  e = errorOf([] { parse("ranges:\n  friction: [low, high]\n"); });
  expectContains(e, "'friction'");
  e = errorOf([] { parse("range:\n  friction: [0.3, 0.8]\n"); });
  expectContains(e, "'range'");
  e = errorOf([] { parse("ranges: [0.3, 0.8]\n"); });
  expectContains(e, "'ranges'");
}

TEST(TerrainRandomisation, RangesThatCanGiveAnInvalidTerrainAreRefused)
{
  const TerrainConfig base = defaultTerrain();
  // A friction below 0 at the range's low end.
  std::string e = errorOf([&] { checkTerrainRandomisation(parse("ranges:\n  friction: [-0.1, 0.5]\n"), base, "ctx"); });
  expectContains(e, "ctx: the terrain with friction -0.1");
  expectContains(e, "key 'friction': value '-0.1' is invalid");
  // Soft ground needs damping: stiffness ranged over a rigid base terrain.
  e = errorOf([&] { checkTerrainRandomisation(parse("ranges:\n  contact_stiffness: [1000, 3000]\n"), base, "ctx"); });
  expectContains(e, "'contact_damping'");
  // Both ranged and positive: valid.
  EXPECT_NO_THROW(checkTerrainRandomisation(
      parse("ranges:\n  contact_stiffness: [1000, 3000]\n  contact_damping: [50, 100]\n"), base, "ctx"));
}

TEST(TerrainRandomisation, EachEpisodesTerrainComesFromItsSeedInsideTheRanges)
{
  const TerrainConfig base = defaultTerrain();
  const TerrainRandomisation r =
      parse("ranges:\n  friction: [0.3, 0.8]\n  anisotropy_along: [0.05, 0.3]\n  linear_damping: [1, 1]\n");
  std::set<double> frictions;
  for (std::uint64_t seed = 0; seed < 200; ++seed)
  {
    const TerrainConfig t = drawTerrain(r, base, seed);
    EXPECT_GE(t.friction, 0.3);
    EXPECT_LT(t.friction, 0.8);
    EXPECT_GE(t.anisotropy_along, 0.05);
    EXPECT_LT(t.anisotropy_along, 0.3);
    EXPECT_EQ(t.linear_damping, 1.0);  // a range of one value
    // Every parameter without a range is the base terrain's.
    EXPECT_EQ(t.anisotropy_side, base.anisotropy_side);
    EXPECT_EQ(t.restitution, base.restitution);
    EXPECT_EQ(t.contact_stiffness, base.contact_stiffness);
    EXPECT_EQ(t.name, "default randomised");
    const TerrainConfig again = drawTerrain(r, base, seed);
    EXPECT_EQ(terrainParameterValues(t), terrainParameterValues(again));
    frictions.insert(t.friction);
  }
  EXPECT_EQ(frictions.size(), 200u);  // different seeds, different terrains
  // Spread over the range, not bunched: both halves drawn often.
  const auto below = std::distance(frictions.begin(), frictions.lower_bound(0.55));
  EXPECT_GT(below, 70);
  EXPECT_LT(below, 130);
  // Without ranges, the base terrain itself.
  EXPECT_EQ(drawTerrain(TerrainRandomisation(), base, 5).name, "default");
}

TEST(TerrainRandomisation, ASoftGroundShareOfTheEpisodesSinksOnMudsContactAndLeavesTheRangesDrawsAsTheyWere)
{
  const TerrainConfig base = defaultTerrain();  // rigid: stiffness and damping 0
  const std::string ranges = "ranges:\n  friction: [0.3, 0.8]\n";
  const TerrainRandomisation rigid = parse(ranges);
  const TerrainRandomisation mixed =
      parse(ranges + "soft_ground: {share: 0.25, contact_stiffness: 3000, contact_damping: 100}\n");
  EXPECT_DOUBLE_EQ(mixed.soft_ground.share, 0.25);
  int soft = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed)
  {
    const TerrainConfig t = drawTerrain(mixed, base, seed);
    // The soft/rigid draw comes after the ranges': the same frictions as without soft ground.
    EXPECT_EQ(t.friction, drawTerrain(rigid, base, seed).friction);
    if (t.contact_stiffness > 0.0)
    {
      ++soft;
      EXPECT_EQ(t.contact_stiffness, 3000.0);
      EXPECT_EQ(t.contact_damping, 100.0);
    }
    else
      EXPECT_EQ(t.contact_damping, 0.0);  // the base's rigid contact, never half of each
    EXPECT_EQ(terrainParameterValues(t), terrainParameterValues(drawTerrain(mixed, base, seed)));
  }
  // A quarter of 400: binomial standard deviation 8.7, so 70..130 fails only for a wrong share.
  EXPECT_GT(soft, 70);
  EXPECT_LT(soft, 130);
  // Soft ground alone is a randomisation; share 1 puts every episode on it.
  const TerrainRandomisation always = parse("soft_ground: {share: 1, contact_stiffness: 3000, contact_damping: 100}\n");
  EXPECT_TRUE(always.enabled());
  EXPECT_EQ(always.describe(), "0 ranges and soft ground in 100.0% of the episodes");
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    EXPECT_EQ(drawTerrain(always, base, seed).contact_stiffness, 3000.0);
  // Share 0 is off: the base terrain itself.
  const TerrainRandomisation off = parse("soft_ground: {share: 0}\n");
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(drawTerrain(off, base, 3).name, "default");
  // Written back only when on (stored configs of runs before soft ground read back unchanged) and read back.
  EXPECT_FALSE(terrainRandomisationToYaml(rigid)["soft_ground"].IsDefined());
  const TerrainRandomisation again = terrainRandomisationFromYaml(terrainRandomisationToYaml(mixed), "again");
  EXPECT_EQ(again.soft_ground.share, 0.25);
  EXPECT_EQ(again.soft_ground.contact_damping, 100.0);
}

TEST(TerrainRandomisation, BadSoftGroundsAreClearErrors)
{
  std::string e = errorOf([] { parse("soft_ground: {share: 1.5, contact_stiffness: 3000, contact_damping: 100}\n"); });
  expectContains(e, "key 'share': value '1.5'");
  expectContains(e, "[0, 1]");
  e = errorOf([] { parse("soft_ground: {share: 0.5, contact_damping: 100}\n"); });
  expectContains(e, "soft_ground: key 'contact_stiffness': value '0.0' is invalid: expected a positive value");
  e = errorOf([] { parse("soft_ground: {share: 0.5, contact_stiffness: 3000, contact_damping: 0}\n"); });
  expectContains(e, "key 'contact_damping': value '0.0' is invalid: expected a positive value");
  e = errorOf([] { parse("soft_ground: {share: 0.5, contact_stifness: 3000, contact_damping: 100}\n"); });
  expectContains(e, "'contact_stifness'");
  e = errorOf([] {
    parse("ranges:\n  contact_stiffness: [1000, 3000]\n  contact_damping: [50, 100]\n"
          "soft_ground: {share: 0.5, contact_stiffness: 3000, contact_damping: 100}\n");
  });
  expectContains(e, "soft ground and a range of 'contact_stiffness' both given: expected one of them");
  // Every drawn terrain is checked on both grounds: a bad range is named with the soft ground's contact too.
  e = errorOf([] {
    checkTerrainRandomisation(
        parse("ranges:\n  friction: [-0.1, 0.5]\nsoft_ground: {share: 0.5, contact_stiffness: 3000, "
              "contact_damping: 100}\n"),
        defaultTerrain(), "ctx");
  });
  expectContains(e, "key 'friction': value '-0.1' is invalid");
}

class RandomisedTaskTest : public ::testing::Test
{
protected:
  RandomisedTaskTest()
  {
    RunSources sources;
    sources.config_dir = kConfigDir;
    sources.terrain = "default";
    run_ = loadRunConfig(sources);
  }
  RunConfig run_;
};

TEST_F(RandomisedTaskTest, TheTaskRunsEachEpisodeOnItsDrawnTerrainFromTheSameStartAndGoal)
{
  const TerrainRandomisation r = parse("ranges:\n  friction: [0.3, 0.8]\n  anisotropy_side: [0.5, 1.0]\n");
  SnakeTask fixed(run_.task, run_.snake, run_.gaits, run_.terrain);
  SnakeTask randomised(run_.task, run_.snake, run_.gaits, run_.terrain);
  randomised.setTerrainRandomisation(r);
  for (std::uint64_t seed : { 11u, 12u })
  {
    EXPECT_EQ(fixed.reset(seed), randomised.reset(seed));
    EXPECT_EQ(fixed.goalX(), randomised.goalX());
    EXPECT_EQ(fixed.goalY(), randomised.goalY());
    EXPECT_EQ(fixed.simulator().world().headX(), randomised.simulator().world().headX());
    const TerrainConfig expected = drawTerrain(r, run_.terrain, seed);
    EXPECT_EQ(randomised.simulator().world().terrainConfig().friction, expected.friction);
    const std::optional<TerrainConfig> reported = randomised.info().terrain;
    ASSERT_TRUE(reported.has_value());
    EXPECT_EQ(terrainParameterValues(*reported), terrainParameterValues(expected));
    EXPECT_EQ(fixed.info().terrain->friction, run_.terrain.friction);
  }
  // The drawn ground acts: a gait on it moves the snake otherwise than on the fixed terrain.
  fixed.reset(11);
  randomised.reset(11);
  fixed.step(0);
  randomised.step(0);
  EXPECT_NE(fixed.simulator().world().headX(), randomised.simulator().world().headX());
  // Back to no ranges: the fixed terrain again.
  randomised.setTerrainRandomisation(TerrainRandomisation());
  randomised.reset(11);
  EXPECT_EQ(randomised.simulator().world().terrainConfig().friction, run_.terrain.friction);
}

TEST_F(RandomisedTaskTest, TheRunConfigSectionComesFromAnOverrideAndIsCheckedAgainstTheTerrain)
{
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("snake_ddqn_randomisation_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.terrain = "default";
  // Off by default: the paper's protocol.
  EXPECT_FALSE(loadRunConfig(sources).terrain_randomisation.enabled());
  EXPECT_EQ(loadRunConfig(sources).effective()["terrain_randomisation"]["ranges"].size(), 0u);

  sources.override_files = { kConfigDir + "/randomised.yaml" };
  const RunConfig run = loadRunConfig(sources);
  ASSERT_TRUE(run.terrain_randomisation.enabled());
  EXPECT_EQ(run.terrain_randomisation.ranges[0].parameter, "friction");
  EXPECT_EQ(run.terrain_randomisation.ranges[4].parameter, "angular_damping");
  EXPECT_EQ(run.effective()["terrain_randomisation"]["ranges"]["anisotropy_side"][0].as<double>(), 0.5);
  // Programs that evaluate on given terrains refuse it rather than ignore it.
  expectContains(errorOf([&] { requireFixedTerrain(run, "terrain_sweep"); }),
                 "terrain_sweep: key 'terrain_randomisation': 5 ranges given: expected none");
  RunConfig soft = run;
  soft.terrain_randomisation.soft_ground = { 0.5, 3000.0, 100.0 };
  expectContains(errorOf([&] { requireFixedTerrain(soft, "terrain_sweep"); }),
                 "5 ranges and soft ground in 50.0% of the episodes given: expected none");
  RunSources fixed;
  fixed.config_dir = kConfigDir;
  EXPECT_NO_THROW(requireFixedTerrain(loadRunConfig(fixed), "x"));

  // A later override merges over an earlier one; a bad range names its file.
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "terrain_randomisation:\n  ranges:\n    friction: [0.9, 0.1]\n";
  sources.override_files.push_back(bad);
  std::string e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, bad + ": terrain_randomisation");
  expectContains(e, "'friction'");
  // A range that makes the run's own terrain invalid (soft contact on mud ranged to rigid stiffness 0).
  std::ofstream(bad) << "terrain_randomisation:\n  ranges:\n    contact_stiffness: [0, 3000]\n";
  sources.override_files = { bad };
  sources.terrain = "mud";
  expectContains(errorOf([&] { loadRunConfig(sources); }), "'contact_damping'");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace snake_ddqn
