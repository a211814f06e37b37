// ConfigReader: the one validated path from YAML to config structs.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "snake_ddqn/config_reader.h"

using snake_ddqn::ConfigError;
using snake_ddqn::ConfigReader;
using snake_ddqn::parseYamlText;

namespace
{
// The message of the ConfigError that `f` throws, or "" if it throws none.
template <typename F>
std::string errorOf(F f)
{
  try
  {
    f();
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ConfigReader, ReadsValuesAndAcceptsIntegersForDoubles)
{
  ConfigReader reader(parseYamlText("a: 1\nb: 2.5\nc: true\nd: text\ne: [1, 2.5]\n", "t"), "t");
  EXPECT_DOUBLE_EQ(reader.getDouble("a", 0.0, 0.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(reader.getDouble("b", 0.0, 0.0, 10.0), 2.5);
  EXPECT_TRUE(reader.getBool("c", false));
  EXPECT_EQ(reader.getString("d", ""), "text");
  EXPECT_EQ(reader.getDoubleList("e", {}, 0.0, 10.0), (std::vector<double>{ 1.0, 2.5 }));
  EXPECT_NO_THROW(reader.finish());
}

TEST(ConfigReader, AbsentKeysTakeTheGivenDefault)
{
  ConfigReader reader(parseYamlText("a: 1\n", "t"), "t");
  EXPECT_EQ(reader.getInt("missing", 7, 0, 10), 7);
  EXPECT_EQ(reader.getInt("a", 0, 0, 10), 1);
}

TEST(ConfigReader, OutOfRangeNamesSourceKeyValueAndRange)
{
  ConfigReader reader(parseYamlText("gamma: 1.5\n", "ddqn.yaml"), "ddqn.yaml: agent");
  const std::string message = errorOf([&] { reader.getDouble("gamma", 0.98, 0.0, 1.0); });
  EXPECT_NE(message.find("ddqn.yaml: agent"), std::string::npos) << message;
  EXPECT_NE(message.find("'gamma'"), std::string::npos) << message;
  EXPECT_NE(message.find("'1.5'"), std::string::npos) << message;
  EXPECT_NE(message.find("[0, 1]"), std::string::npos) << message;
}

TEST(ConfigReader, WrongTypesAreRejected)
{
  ConfigReader reader(parseYamlText("n: 1.5\nx: abc\nb: 3\nl: 2\ns: [1]\nbig: 99999999999999999999\n", "t"), "t");
  EXPECT_NE(errorOf([&] { reader.getInt("n", 0, 0, 10); }), "");
  EXPECT_NE(errorOf([&] { reader.getDouble("x", 0, 0, 10); }), "");
  EXPECT_NE(errorOf([&] { reader.getBool("b", false); }), "");
  EXPECT_NE(errorOf([&] { reader.getDoubleList("l", {}, 0, 10); }), "");
  EXPECT_NE(errorOf([&] { reader.getString("s", ""); }), "");
  EXPECT_NE(errorOf([&] { reader.getInt64("big", 0, 0, 10); }), "");
}

TEST(ConfigReader, NanAndInfinityAreNotNumbers)
{
  ConfigReader reader(parseYamlText("a: .nan\nb: .inf\nc: nan\n", "t"), "t");
  EXPECT_NE(errorOf([&] { reader.getDouble("a", 0, -1e9, 1e9); }), "");
  EXPECT_NE(errorOf([&] { reader.getDouble("b", 0, -1e9, 1e9); }), "");
  EXPECT_NE(errorOf([&] { reader.getDouble("c", 0, -1e9, 1e9); }), "");
}

TEST(ConfigReader, UnknownKeyIsAnErrorWithDidYouMean)
{
  ConfigReader reader(parseYamlText("gama: 0.9\n", "t"), "t");
  reader.getDouble("gamma", 0.98, 0.0, 1.0);
  const std::string message = errorOf([&] { reader.finish(); });
  EXPECT_NE(message.find("unknown key 'gama'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'gamma'"), std::string::npos) << message;
}

TEST(ConfigReader, StringChoicesSuggestTheNearest)
{
  ConfigReader reader(parseYamlText("loss: hubr\n", "t"), "t");
  const std::string message = errorOf([&] { reader.getString("loss", "mse", { "mse", "huber" }); });
  EXPECT_NE(message.find("did you mean 'huber'"), std::string::npos) << message;
}

TEST(ConfigReader, NestedMappingsCarryTheirContext)
{
  ConfigReader top(parseYamlText("agent:\n  batch_size: -3\n", "ddqn.yaml"), "ddqn.yaml");
  ConfigReader agent = top.child("agent");
  const std::string message = errorOf([&] { agent.getInt("batch_size", 64, 1, 1000); });
  EXPECT_NE(message.find("ddqn.yaml: agent: key 'batch_size'"), std::string::npos) << message;
}

TEST(ConfigReader, ChildThatIsNotAMappingIsRejected)
{
  ConfigReader top(parseYamlText("agent: 3\n", "t"), "t");
  EXPECT_NE(errorOf([&] { top.child("agent"); }), "");
}

TEST(YamlText, MalformedEmptyAndNonMappingAreErrors)
{
  EXPECT_NE(errorOf([] { parseYamlText("a: [1, 2\n", "bad.yaml"); }).find("bad.yaml: malformed YAML"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseYamlText("", "empty.yaml"); }).find("empty"), std::string::npos);
  EXPECT_NE(errorOf([] { parseYamlText("# only a comment\n", "c.yaml"); }), "");
  EXPECT_NE(errorOf([] { parseYamlText("- 1\n- 2\n", "list.yaml"); }), "");
}

TEST(YamlFile, MissingFileIsAnErrorNamingIt)
{
  const std::string message = errorOf([] { snake_ddqn::loadYamlFile("/nonexistent/dir/x.yaml"); });
  EXPECT_NE(message.find("/nonexistent/dir/x.yaml"), std::string::npos) << message;
}

TEST(ClosestMatch, FindsNearMissesOnly)
{
  EXPECT_EQ(snake_ddqn::closestMatch("wodden", { "wooden", "mud" }), "wooden");
  EXPECT_EQ(snake_ddqn::closestMatch("zzzzzzzz", { "wooden", "mud" }), "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
