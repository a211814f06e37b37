// CommandLine: typed, range-checked options; a bad argument exits with kExitBadInput naming flag and value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"

namespace snake_ddqn
{
namespace
{
struct Options
{
  std::string name = "default";
  std::string mode;
  long long count = 3;
  int small = 1;
  double x = 0.5;
  bool on = false;
  std::vector<std::string> sets;
};

CommandLine parserFor(Options& o)
{
  CommandLine cli("prog", "  exit status: 0 done");
  cli.text("--name", o.name, "a name")
      .choice("--mode", o.mode, { "a", "b" }, "the mode", true)
      .integer("--count", o.count, 0, 100, "a count")
      .integer("--small", o.small, 1, 2, "a small one")
      .number("--x", o.x, 0.0, 1.0, "a fraction")
      .flag("--on", o.on, "a switch")
      .list("--set", o.sets, "repeatable");
  return cli;
}

void parse(Options& o, std::vector<std::string> args)
{
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  parserFor(o).parse(static_cast<int>(argv.size()), argv.data());
}

TEST(CommandLine, ParsesTypedValuesAndKeepsDefaults)
{
  Options o;
  parse(o, { "--mode", "b", "--count", "42", "--x", "0.25", "--on", "--set", "p=1", "--set", "q=2" });
  EXPECT_EQ(o.mode, "b");
  EXPECT_EQ(o.count, 42);
  EXPECT_DOUBLE_EQ(o.x, 0.25);
  EXPECT_TRUE(o.on);
  EXPECT_EQ(o.sets, (std::vector<std::string>{ "p=1", "q=2" }));
  EXPECT_EQ(o.name, "default");
  EXPECT_EQ(o.small, 1);
}

TEST(CommandLine, BadArgumentsExitWithBadInputNamingFlagAndValue)
{
  const auto bad = [](std::vector<std::string> args) {
    Options o;
    parse(o, args);
  };
  EXPECT_EXIT(bad({ "--mode", "a", "--count", "12x" }), ::testing::ExitedWithCode(kExitBadInput),
              "--count '12x': expected an integer in \\[0, 100\\]");
  EXPECT_EXIT(bad({ "--mode", "a", "--count", "101" }), ::testing::ExitedWithCode(kExitBadInput), "--count '101'");
  EXPECT_EXIT(bad({ "--mode", "a", "--small", "99999999999" }), ::testing::ExitedWithCode(kExitBadInput),
              "--small '99999999999'");
  EXPECT_EXIT(bad({ "--mode", "a", "--x", "nan" }), ::testing::ExitedWithCode(kExitBadInput), "--x 'nan'");
  EXPECT_EXIT(bad({ "--mode", "c" }), ::testing::ExitedWithCode(kExitBadInput), "--mode 'c': expected one of a, b");
  EXPECT_EXIT(bad({ "--count", "1" }), ::testing::ExitedWithCode(kExitBadInput), "--mode is required");
  EXPECT_EXIT(bad({ "--mode", "a", "--speed", "1" }), ::testing::ExitedWithCode(kExitBadInput),
              "unknown argument '--speed'");
  EXPECT_EXIT(bad({ "--mode", "a", "--name" }), ::testing::ExitedWithCode(kExitBadInput), "--name: missing value");
  EXPECT_EXIT(bad({ "--mode", "a", "--name", "" }), ::testing::ExitedWithCode(kExitBadInput),
              "--name '': expected a non-empty value");
  EXPECT_EXIT(bad({ "--help" }), ::testing::ExitedWithCode(kExitSuccess), "");
}

TEST(CommandLine, UsageListsEveryOption)
{
  Options o;
  const std::string usage = parserFor(o).usage();
  for (const char* part : { "usage: prog", "--mode NAME", "[--count N]", "[--on]", "exit status" })
    EXPECT_NE(usage.find(part), std::string::npos) << part << " not in " << usage;
}

// A required repeatable option: absent is refused naming it, the usage shows it unbracketed with its value's
// name, and every value given is kept in order.
TEST(CommandLine, RequiredListNeedsOneValueAndKeepsAll)
{
  std::vector<std::string> dirs;
  CommandLine cli("prog", "  exit status: 0 done");
  cli.list("--data", dirs, "a directory (repeatable)", true, "DIR");
  const std::string usage = cli.usage();
  EXPECT_NE(usage.find("usage: prog --data DIR"), std::string::npos) << usage;
  std::vector<std::string> args = { "prog", "--data", "a", "--data", "b" };
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  cli.parse(static_cast<int>(argv.size()), argv.data());
  EXPECT_EQ(dirs, (std::vector<std::string>{ "a", "b" }));
  EXPECT_EXIT(cli.parse(1, argv.data()), ::testing::ExitedWithCode(kExitBadInput), "--data is required");
}

}  // namespace
}  // namespace snake_ddqn
