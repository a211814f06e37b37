// Obstacle layout mixtures: each episode's obstacles drawn from one random layout of several, picked from the
// episode's seed; the file's form (names) and the record's (the members held); the errors of a bad mixture.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

#include "config_test_util.h"
#include "layout_test_util.h"
#include "obstacle_test_util.h"

using namespace snake_ddqn;
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;
using snake_ddqn::test::kSnakeBody;
using snake_ddqn::test::kTaskArena;
using snake_ddqn::test::libraryOf;
using snake_ddqn::test::sameLayout;

namespace
{
const StartPose kStart{ -1.5, 0.5, 0.3 };
const PlanePoint kGoal{ 1.8, -0.7 };

/// Two random layouts, a map and a mixture `m` whose entry is `mixture`.
ObstacleLayoutLibrary withMixture(const std::string& mixture)
{
  return libraryOf("layouts:\n"
                   "  few: {random: {count: 2}}\n"
                   "  many: {random: {count: 5, on_line: 2}}\n"
                   "  wall: {map: {start: {x: -1.8, y: 0.0}, goal: {x: 2.2, y: 0.0}, obstacles: []}}\n"
                   "  m: " +
                   mixture + "\n");
}
}  // namespace

TEST(LayoutMixture, EachEpisodeDrawsOneMemberAsThatMemberAloneWould)
{
  const ObstacleLayoutLibrary library = ObstacleLayoutLibrary::load(test::kShippedLayoutsFile);
  const ObstacleLayout& mixed = library.get("random_mixed_walls");
  ASSERT_NE(mixed.mixture(), nullptr);
  EXPECT_EQ(mixed.random(), nullptr);
  EXPECT_EQ(mixed.map(), nullptr);
  EXPECT_EQ(mixed.mixture()->names, (std::vector<std::string>{ "random_long_walls", "random_walls_moving" }));
  const std::vector<const ObstacleLayout*> members = { &library.get("random_long_walls"),
                                                       &library.get("random_walls_moving") };
  int drawn[2] = { 0, 0 };
  for (std::uint64_t seed = 1; seed <= 200; ++seed)
  {
    const std::size_t k = layoutMemberIndex(seed, members.size());
    ASSERT_LT(k, members.size());
    ++drawn[k];
    EXPECT_EQ(layoutMemberIndex(seed, members.size()), k) << "the same seed, the same member";
    // The obstacles of the member alone, for the same episode: the pick moves none of its draws.
    EXPECT_TRUE(sameLayout(drawLayout(mixed, kTaskArena, kStart, kGoal, kSnakeBody, seed),
                           drawLayout(*members[k], kTaskArena, kStart, kGoal, kSnakeBody, seed)))
        << "seed " << seed;
  }
  // Both kinds, about half each (200 fair picks fall outside 70..130 with probability 2e-5; the seeds are fixed).
  EXPECT_GE(drawn[0], 70);
  EXPECT_LE(drawn[0], 130);
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    EXPECT_EQ(layoutMemberIndex(seed, 1), 0u);
  EXPECT_NO_THROW(checkLayout(mixed, kTaskArena, kSnakeBody, ReachabilityGrid{}));
}

TEST(LayoutMixture, ListsRandomLayoutsOfTheFileAndItsRecordHoldsThem)
{
  const ObstacleLayoutLibrary library = withMixture("{mixture: [many, few]}");
  const LayoutMixture& mixture = *library.get("m").mixture();
  EXPECT_EQ(mixture.names, (std::vector<std::string>{ "many", "few" }));
  ASSERT_EQ(mixture.members.size(), 2u);
  EXPECT_EQ(mixture.members[0].count, 5);
  EXPECT_EQ(mixture.members[0].on_line, 2);
  EXPECT_EQ(mixture.members[1].count, 2);

  // The record holds the members' values, so it reads back alone (without 'few' and 'many' beside it).
  const YAML::Node record = obstacleLayoutToYaml(library.get("m"));
  EXPECT_EQ(record["mixture"]["many"]["random"]["count"].as<int>(), 5);
  YAML::Node alone(YAML::NodeType::Map);
  alone["layouts"]["again"] = record;
  YAML::Emitter text;
  text << alone;
  const ObstacleLayoutLibrary read_back = libraryOf(text.c_str());
  const ObstacleLayout& again = read_back.get("again");
  ASSERT_NE(again.mixture(), nullptr);
  EXPECT_EQ(again.mixture()->names, mixture.names);
  YAML::Emitter first, second;
  first << record;
  second << obstacleLayoutToYaml(again);
  EXPECT_EQ(std::string(first.c_str()), std::string(second.c_str()));
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    EXPECT_TRUE(sameLayout(drawLayout(library.get("m"), kTaskArena, kStart, kGoal, kSnakeBody, seed),
                           drawLayout(again, kTaskArena, kStart, kGoal, kSnakeBody, seed)));
}

TEST(LayoutMixture, BadMixturesAreRefusedByName)
{
  const auto error = [](const std::string& mixture) { return errorOf([&] { withMixture(mixture); }); };
  expectContains(error("{mixture: []}"), "test.yaml: layouts: m: key 'mixture': value '[]' is invalid: expected a "
                                         "list of random layout names of this file, or a mapping of names to "
                                         "{random: {...}} (at least one)");
  expectContains(error("{mixture: [few, few]}"), "key 'mixture': value 'few' is invalid: expected each member once");
  expectContains(error("{mixture: [few, meny]}"),
                 "test.yaml: layouts: m: mixture: unknown obstacle layout 'meny': expected one of few, many, wall, m "
                 "(did you mean 'many'?)");
  expectContains(error("{mixture: [few, wall]}"),
                 "key 'mixture': value 'wall' is invalid: expected the name of a random layout of test.yaml (a map "
                 "has its own start and goal; a mixture's members are not mixtures)");
  expectContains(error("{mixture: [few, m]}"), "key 'mixture': value 'm' is invalid: expected the name of a random");
  expectContains(error("{mixture: 3}"), "key 'mixture': value '3' is invalid: expected a list of random layout");
  expectContains(error("{mixture: [few], random: {}}"), "more than one of 'random', 'map' and 'mixture'");
  expectContains(error("{mixture: {x: {map: {start: {x: -1.8, y: 0.0}, goal: {x: 2.2, y: 0.0}}}}}"),
                 "key 'mixture': value 'x' is invalid: expected members that are random layouts");
  expectContains(error("{mixture: {x: {random: {cout: 2}}}}"),
                 "test.yaml: layouts: m: mixture: x: random: unknown key 'cout' (did you mean 'count'?)");

  // The arena checks name the member.
  const ObstacleLayoutLibrary big = libraryOf("layouts:\n  wide: {random: {clearance: 50.0}}\n"
                                              "  m: {mixture: [wide]}\n");
  expectContains(errorOf([&] { checkLayout(big.get("m"), kTaskArena, kSnakeBody, ReachabilityGrid{}); }),
                 "test.yaml: layouts: m: mixture: wide: key 'clearance': value '50.0' is invalid: expected less "
                 "than the arena's diagonal");
}
