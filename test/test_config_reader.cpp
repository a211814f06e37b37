// ConfigReader: the one validated path from YAML to config structs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

#include "config_test_util.h"

using snake_ddqn::closestMatch;
using snake_ddqn::ConfigError;
using snake_ddqn::ConfigReader;
using snake_ddqn::parseYamlText;

namespace
{
using snake_ddqn::test::errorOf;
// The message of the ConfigError that `f` throws, or "" if it throws none.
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

TEST(ConfigReader, ASwapOfTwoNeighbouringLettersIsOneEdit)
{
  // "lenght" is one swap from "length" but two substitutions: the swap must win over "height" (two edits).
  EXPECT_EQ(closestMatch("lenght", { "height", "length", "width" }), "length");
  EXPECT_EQ(closestMatch("lenght", { "height", "width" }), "height");
  EXPECT_EQ(closestMatch("gmama", { "gamma" }), "gamma");
  // Still a near miss only: "abc" is three edits from "xyz".
  EXPECT_EQ(closestMatch("abc", { "xyz" }), "");
  // In a config file: the misspelt key of an obstacle.
  ConfigReader reader(parseYamlText("lenght: 0.4\n", "obstacle"), "obstacle");
  reader.getDouble("height", 0.3, 0.0, 10.0);
  reader.getDouble("length", 0.3, 0.0, 10.0);
  const std::string message = errorOf([&] { reader.finish(); });
  EXPECT_NE(message.find("did you mean 'length'"), std::string::npos) << message;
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

TEST(ConfigReader, KindTellsEachFormWithoutMarkingTheKeyRead)
{
  ConfigReader reader(parseYamlText("l: [a]\nm: {x: 1}\ns: 3\nn: ~\n", "t"), "t");
  using Kind = ConfigReader::ValueKind;
  EXPECT_EQ(reader.kind("l"), Kind::list);
  EXPECT_EQ(reader.kind("m"), Kind::mapping);
  EXPECT_EQ(reader.kind("s"), Kind::scalar);
  EXPECT_EQ(reader.kind("n"), Kind::null);
  EXPECT_EQ(reader.kind("absent"), Kind::absent);
  // Asking is not reading: every key is still unknown to finish().
  EXPECT_NE(errorOf([&] { reader.finish(); }).find("'l'"), std::string::npos);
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

namespace
{
// A file of its own in the temporary directory, removed at the end of the test.
class TempFile
{
public:
  explicit TempFile(const std::string& name)
    : path_((std::filesystem::temp_directory_path() / ("snake_ddqn_" + name + "_" + std::to_string(::getpid())))
                .string())
  {
  }
  ~TempFile() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }
  void write(const std::string& text) const { std::ofstream(path_, std::ios::binary) << text; }

private:
  std::string path_;
};

double secondsOf(const std::function<void()>& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

TEST(YamlFile, EmptyFileAndDirectoryAreErrorsNamingThem)
{
  TempFile empty("empty.yaml");
  empty.write("");
  std::string message = errorOf([&] { snake_ddqn::loadYamlFile(empty.path()); });
  EXPECT_NE(message.find(empty.path() + ": the file is empty"), std::string::npos) << message;

  TempFile blank("blank.yaml");
  blank.write("\n\n   \n# nothing but a comment\n");
  message = errorOf([&] { snake_ddqn::loadYamlFile(blank.path()); });
  EXPECT_NE(message.find("empty"), std::string::npos) << message;

  TempFile dir("a_dir.yaml");
  std::filesystem::create_directories(dir.path());
  message = errorOf([&] { snake_ddqn::loadYamlFile(dir.path()); });
  EXPECT_NE(message.find(dir.path() + ": is a directory"), std::string::npos) << message;
}

TEST(YamlFile, HugeFilesAreRefusedWithoutReadingThem)
{
  // 50 MB (sparse, so the test writes nothing): refused from its size, at once, naming size and limit.
  TempFile huge("huge.yaml");
  {
    std::ofstream out(huge.path(), std::ios::binary);
    out << "a: 1\n";
  }
  std::filesystem::resize_file(huge.path(), 50u << 20);
  std::string message;
  const double seconds = secondsOf([&] { message = errorOf([&] { snake_ddqn::loadYamlFile(huge.path()); }); });
  EXPECT_NE(message.find(huge.path()), std::string::npos) << message;
  EXPECT_NE(message.find("52428800 bytes"), std::string::npos) << message;
  EXPECT_NE(message.find("at most " + std::to_string(snake_ddqn::kMaxYamlFileBytes)), std::string::npos) << message;
  EXPECT_LT(seconds, 1.0);

  // Something endless that is not a regular file: the read stops after the limit.
  message = errorOf([] { snake_ddqn::loadYamlFile("/dev/zero"); });
  EXPECT_NE(message.find("/dev/zero: more than"), std::string::npos) << message;

  // Just under the limit still loads (a long but legal file).
  TempFile big("big.yaml");
  {
    std::ofstream out(big.path(), std::ios::binary);
    out << "a: 1\n";
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (std::size_t written = 5; written + comment.size() < snake_ddqn::kMaxYamlFileBytes; written += comment.size())
      out << comment;
  }
  EXPECT_EQ(errorOf([&] { snake_ddqn::loadYamlFile(big.path()); }), "");
}

TEST(YamlText, AliasBombsAndDeepNestingAreRefused)
{
  // "Billion laughs": 9 levels of 10 aliases each expand to 10^9 values, from 500 bytes of text. Refused after
  // kMaxYamlNodes, quickly, instead of exploding later in a merge, a clone or the log of the values in effect.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level)
  {
    const std::string prev = "*a" + std::to_string(level - 1);
    bomb += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i)
      bomb += (i ? ", " : "") + prev;
    bomb += "]\n";
  }
  std::string message;
  const double seconds = secondsOf([&] { message = errorOf([&] { parseYamlText(bomb, "bomb.yaml"); }); });
  EXPECT_NE(message.find("bomb.yaml: the YAML document holds more than"), std::string::npos) << message;
  EXPECT_LT(seconds, 2.0);

  // Nesting: ours (64) and yaml-cpp's own guard (a parse error, not a stack overflow).
  const auto nested = [](int depth) { return "a: " + std::string(depth, '[') + std::string(depth, ']') + "\n"; };
  EXPECT_EQ(errorOf([&] { parseYamlText(nested(50), "ok.yaml"); }), "");
  message = errorOf([&] { parseYamlText(nested(100), "deep.yaml"); });
  EXPECT_NE(message.find("deep.yaml: the YAML document is nested deeper than 64"), std::string::npos) << message;
  message = errorOf([&] { parseYamlText(nested(100000), "deeper.yaml"); });
  EXPECT_NE(message.find("deeper.yaml: malformed YAML"), std::string::npos) << message;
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

TEST(MergeYaml, LinearInTheSizeOfTheMappings)
{
  // Two mappings of n keys each, half of them shared: 10 times the keys take about 10 times as long (a
  // lookup per key through yaml-cpp's operator[] made it quadratic).
  const auto mapping = [](int n, int offset) {
    YAML::Node node(YAML::NodeType::Map);
    for (int i = 0; i < n; ++i)
      node.force_insert("k" + std::to_string(i + offset), i);
    return node;
  };
  const auto seconds = [&](int n) {
    const YAML::Node base = mapping(n, 0);
    const YAML::Node over = mapping(n, n / 2);
    double best = 1e9;
    for (int rep = 0; rep < 3; ++rep)
    {
      const auto start = std::chrono::steady_clock::now();
      const YAML::Node merged = snake_ddqn::mergeYaml(base, over);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      EXPECT_EQ(merged.size(), static_cast<std::size_t>(n + n / 2));
    }
    return best;
  };
  const double small = seconds(2000);
  const double large = seconds(20000);
  EXPECT_LT(large, 30.0 * small) << "2,000 keys: " << small << " s, 20,000: " << large << " s";
}

TEST(MergeYaml, KeepsTheBaseOrderAndAppendsNewKeys)
{
  const YAML::Node merged =
      snake_ddqn::mergeYaml(parseYamlText("a: 1\nb: {x: 1, y: 2}\nc: 3\n", "base"), parseYamlText("d: 4\nb: {y: 5}\n", "over"));
  std::vector<std::string> keys;
  for (auto it = merged.begin(); it != merged.end(); ++it)
    keys.push_back(it->first.Scalar());
  EXPECT_EQ(keys, (std::vector<std::string>{ "a", "b", "c", "d" }));
  EXPECT_EQ(merged["b"]["x"].as<int>(), 1);
  EXPECT_EQ(merged["b"]["y"].as<int>(), 5);
}

TEST(DescribeChoices, ListsAFewDozenNamesAndCountsTheRest)
{
  EXPECT_EQ(snake_ddqn::describeChoices({ "a", "b" }), "a, b");
  std::vector<std::string> names;
  for (int i = 0; i < 100; ++i)
    names.push_back("n" + std::to_string(i));
  const std::string text = snake_ddqn::describeChoices(names);
  EXPECT_NE(text.find("n29, ... and 70 more"), std::string::npos) << text;
  EXPECT_EQ(text.find("n30"), std::string::npos) << text;
}

TEST(YamlMember, FindsAKeyWithoutInsertingIt)
{
  const YAML::Node map = parseYamlText("a: 1\n", "t");
  EXPECT_EQ(snake_ddqn::yamlMember(map, "a").as<int>(), 1);
  EXPECT_FALSE(snake_ddqn::yamlMember(map, "b").IsDefined());
  EXPECT_FALSE(snake_ddqn::yamlMember(YAML::Node("scalar"), "a").IsDefined());
  EXPECT_EQ(map.size(), 1u);
}
