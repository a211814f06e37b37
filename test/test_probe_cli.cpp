// snake_probe on bad input: every wrong argument or configuration file ends it with exit status 2, nothing on
// stdout, and one message on stderr naming the file, the key, the value and what was expected. And its
// --trace file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "process_util.h"

namespace snake_ddqn
{
namespace
{
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

class ProbeCliTest : public ::testing::Test
{
protected:
  ProbeCliTest()
    : dir_(std::filesystem::temp_directory_path() / ("snake_ddqn_probe_cli_" + std::to_string(::getpid())))
  {
    std::filesystem::create_directories(dir_);
  }
  ~ProbeCliTest() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) const
  {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string shipped(const std::string& name)
  {
    std::ifstream in(kConfigDir + "/" + name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  /// A shipped file with its first occurrence of `from` replaced by `to`.
  std::string edited(const std::string& name, const std::string& from, const std::string& to) const
  {
    std::string text = shipped(name);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << name;
    if (at != std::string::npos)
      text.replace(at, from.size(), to);
    return file("edited_" + name, text);
  }

  static test::ProcessResult probe(std::vector<std::string> args)
  {
    args.insert(args.begin(), SNAKE_PROBE_EXECUTABLE);
    return test::runProcess(args, 60.0);
  }
  /// Bad input: status 2, no output, one stderr line "snake_probe: ..." holding every part of `parts`.
  static void expectBadInput(const std::vector<std::string>& args, const std::vector<std::string>& parts,
                             bool usage = false)
  {
    const test::ProcessResult r = probe(args);
    std::string cmd;
    for (const auto& a : args)
      cmd += " " + a;
    SCOPED_TRACE("snake_probe" + cmd + "\nstderr: " + r.err);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.out, "");
    ASSERT_EQ(r.err.rfind("snake_probe: ", 0), 0u);
    const std::string first_line = r.err.substr(0, r.err.find('\n'));
    for (const auto& part : parts)
      EXPECT_NE(first_line.find(part), std::string::npos) << "'" << part << "' missing";
    if (usage)
      EXPECT_NE(r.err.find("usage: snake_probe"), std::string::npos);
    else
      EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line";
  }

  std::filesystem::path dir_;
};

const std::vector<std::string> kRun = { "--terrain", "mud", "--gait", "rectilinear", "--actions", "1" };

std::vector<std::string> with(std::vector<std::string> args, const std::string& flag, const std::string& value)
{
  args.push_back(flag);
  args.push_back(value);
  return args;
}

TEST_F(ProbeCliTest, GoodInputRuns)
{
  const test::ProcessResult r = probe(kRun);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"summary\":true"), std::string::npos) << r.out;
}

TEST_F(ProbeCliTest, BadArguments)
{
  expectBadInput({ "--terrain", "mud", "--gait", "rectilinear", "--actions", "many" },
                 { "--actions 'many'", "an integer >= 0" }, true);
  expectBadInput({ "--terrain", "mud", "--gait", "rectilinear" }, { "--actions is required" }, true);
  expectBadInput(with(kRun, "--speed", "1"), { "unknown argument '--speed'" }, true);
  expectBadInput({ "--terrain", "mudd", "--gait", "rectilinear", "--actions", "1" },
                 { "terrains.yaml", "unknown terrain 'mudd'", "did you mean 'mud'" });
  expectBadInput({ "--terrain", "mud", "--gait", "rectiliner", "--actions", "1" },
                 { "unknown gait 'rectiliner'", "did you mean 'rectilinear'" });
}

TEST_F(ProbeCliTest, MalformedEmptyMissingAndDirectoryFiles)
{
  const std::string malformed = file("malformed.yaml", "physics: {time_step: 0.004\nbody: [\n");
  expectBadInput(with(kRun, "--snake", malformed), { malformed, "malformed YAML at line" });
  const std::string empty = file("empty.yaml", "");
  expectBadInput(with(kRun, "--gaits", empty), { empty, "the file is empty" });
  expectBadInput(with(kRun, "--terrains", "/nonexistent/terrains.yaml"),
                 { "/nonexistent/terrains.yaml", "cannot open" });
  expectBadInput(with(kRun, "--snake", dir_.string()), { dir_.string(), "is a directory" });
}

TEST_F(ProbeCliTest, WrongTypesUnknownKeysRangesAndContradictions)
{
  std::string path = edited("snake.yaml", "time_step: 0.008333333333333333", "time_step: fast");
  expectBadInput(with(kRun, "--snake", path), { path, "'time_step'", "'fast'", "a number in" });
  path = edited("snake.yaml", "gravity:", "gravty:");
  expectBadInput(with(kRun, "--snake", path), { path, "unknown key 'gravty'", "did you mean 'gravity'" });
  path = edited("snake.yaml", "link_count: 11", "link_count: 1");
  expectBadInput(with(kRun, "--snake", path), { path, "'link_count'", "'1'", "[" });
  path = edited("gaits.yaml", "frequency: 1.0", "frequency: -1.0");
  expectBadInput(with(kRun, "--gaits", path), { path, "'frequency'", "'-1.0'" });
  // Contradictory: the gait blend takes longer than the whole action.
  path = edited("gaits.yaml", "transition_time: 0.5", "transition_time: 2.0");
  expectBadInput(with(kRun, "--gaits", path), { path, "transition_time", "action_duration" });
  path = edited("terrains.yaml", "friction: 0.8", "friction: [0.8]");
  expectBadInput(with(kRun, "--terrains", path), { path, "'friction'", "<a list>" });
}

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
    cells.push_back(cell);
  return cells;
}

TEST_F(ProbeCliTest, TraceHasEveryLinkAndJointAfterEveryPhysicsStep)
{
  const std::string trace = (dir_ / "trace.csv").string();
  file("trace.csv", "an older trace\n");  // replaced, not appended to
  const test::ProcessResult r =
      probe({ "--terrain", "concrete", "--gait", "rectilinear", "--actions", "2", "--seed", "3", "--trace", trace });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(trace);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = splitCsv(line);
  ASSERT_EQ(header.size(), 1u + 11u * 6u + 10u * 3u);
  EXPECT_EQ(header[0], "t");
  EXPECT_EQ(header[1], "link0_x");
  EXPECT_EQ(header[6], "link0_yaw");
  EXPECT_EQ(header[66], "link10_yaw");
  EXPECT_EQ(header[67], "joint0_angle");
  EXPECT_EQ(header[96], "joint9_torque");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line))
  {
    std::vector<double> row;
    for (const auto& cell : splitCsv(line))
      row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), header.size()) << line;
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u * 120u);  // 2 actions of 1 s at 120 Hz
  EXPECT_NEAR(rows.front()[0], 1.0 / 120.0, 1e-6);
  EXPECT_NEAR(rows.back()[0], 2.0, 1e-6);
  // The head's position at the end is the last action's line; its heading starts at seed 3's 21.156 deg.
  const std::string last = r.out.substr(r.out.find("\"action\":1,"));
  const auto number = [&](const std::string& key) { return std::stod(last.substr(last.find(key) + key.size())); };
  EXPECT_NEAR(rows.back()[1], number("\"x\":"), 1e-5);
  EXPECT_NEAR(rows.back()[2], number("\"y\":"), 1e-5);
  EXPECT_NEAR(rows.back()[6], number("\"yaw_deg\":"), 1e-3);
  EXPECT_NEAR(rows.front()[6], 21.156, 0.05);
  for (const auto& row : rows)
  {
    for (int link = 0; link < 11; ++link)
      EXPECT_LT(std::abs(row[1 + 6 * link + 3]), 20.0) << "link " << link << " rolled at t = " << row[0];
    for (int joint = 0; joint < 10; ++joint)
    {
      const double angle = row[67 + 3 * joint], target = row[68 + 3 * joint], torque = row[69 + 3 * joint];
      // Pitch joints (even) lift the body: the middle ones lag up to ~0.5 rad at the 2.5 N m limit. The yaw
      // joints (odd) of rectilinear are held straight.
      EXPECT_LT(std::abs(angle - target), joint % 2 == 0 ? 0.6 : 0.05) << "joint " << joint << " at t = " << row[0];
      EXPECT_LE(std::abs(torque), 2.5 + 1e-4);
      if (joint % 2 == 1)
      {
        EXPECT_EQ(target, 0.0);
      }
    }
  }
  expectBadInput(with(kRun, "--trace", (dir_ / "missing" / "trace.csv").string()),
                 { "--trace", "missing/trace.csv", "cannot open for writing" });
}

TEST_F(ProbeCliTest, HugeFileIsRefusedAtOnce)
{
  // 50 MB: refused from its size (a sparse file, so nothing is written), well within the test's timeout.
  const std::string huge = file("huge.yaml", "physics: {}\n");
  std::filesystem::resize_file(huge, 50u << 20);
  const auto start = std::chrono::steady_clock::now();
  expectBadInput(with(kRun, "--snake", huge), { huge, "52428800 bytes", "at most" });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

}  // namespace
}  // namespace snake_ddqn
