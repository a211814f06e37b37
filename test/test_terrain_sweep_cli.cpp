// terrain_sweep and scripts/plot_sweep.py end to end on a small grid (2 x 2 cells, 3 episodes): the CSV's
// columns and rows, the values in effect, the table and both heat maps; bad input exits 2 with a message.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "process_util.h"

namespace
{
namespace fs = std::filesystem;
const std::string kSource = SNAKE_DDQN_SOURCE_DIR;

class TerrainSweepCli : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("snake_ddqn_test_sweep_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) const
  {
    std::ofstream((dir_ / name).string()) << text;
    return (dir_ / name).string();
  }
  static std::string read(const fs::path& path)
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static snake_ddqn::test::ProcessResult sweep(std::vector<std::string> args)
  {
    args.insert(args.begin(), TERRAIN_SWEEP_EXECUTABLE);
    return snake_ddqn::test::runProcess(args, 300.0);
  }

  fs::path dir_;
};

TEST_F(TerrainSweepCli, ASmallSweepWritesItsCsvTableAndHeatMaps)
{
  const std::string grid =
      file("grid.yaml", "base_terrain: default\nepisodes: 3\naxes:\n  friction: [0.3, 0.8]\n  anisotropy_along: [0.05, 0.2]\n");
  const std::string out = (dir_ / "out").string();
  const auto r = sweep({ "--out", out, "--sweep", grid, "--checkpoint", kSource + "/models/best.pt", "--policy",
                         "checkpoint", "--policy", "heuristic", "--threads", "2" });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(fs::path(out) / "sweep.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header, "cell,friction,anisotropy_along,policy,episodes,successes,failures,efficiency,mean_reward,"
                    "mean_steps,mean_success_steps");
  int rows = 0;
  for (std::string line; std::getline(lines, line);)
    ++rows;
  EXPECT_EQ(rows, 8);  // 4 cells x 2 policies
  EXPECT_NE(csv.find("\n3,0.8,0.2,heuristic,3,"), std::string::npos) << csv;
  const std::string effective = read(fs::path(out) / "sweep_config.yaml");
  EXPECT_NE(effective.find("base_terrain_definition"), std::string::npos);
  EXPECT_NE(effective.find("models/best.pt"), std::string::npos);

  // Trained on friction 0.3-0.5 only: the two cells of friction 0.8 are held out.
  const std::string ranges = file("ranges.yaml", "terrain_randomisation:\n  ranges:\n    friction: [0.3, 0.5]\n");
  const auto plot = snake_ddqn::test::runProcess(
      { "/usr/bin/python3", kSource + "/scripts/plot_sweep.py", "--csv", out + "/sweep.csv", "--terrains",
        kSource + "/config/terrains.yaml", "--training-ranges", ranges },
      120.0);
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  const std::string table = read(fs::path(out) / "sweep.md");
  EXPECT_NE(table.find("| friction | anisotropy_along | checkpoint success | heuristic success |"), std::string::npos)
      << table;
  const std::string rows_text = table.substr(0, table.find("\n\n"));
  EXPECT_EQ(std::count(rows_text.begin(), rows_text.end(), '\n'), 5) << table;  // header, rule, 4 cells
  EXPECT_NE(table.find("| held out |"), std::string::npos) << table;
  int held_out = 0;
  for (std::size_t at = rows_text.find("| yes |"); at != std::string::npos; at = rows_text.find("| yes |", at + 1))
    ++held_out;
  EXPECT_EQ(held_out, 2) << table;  // the two rows of friction 0.8
  EXPECT_NE(table.find("RESULT held_out_cells "), std::string::npos) << table;
  EXPECT_NE(table.find("RESULT cells_steps_at_most_1.1 "), std::string::npos) << table;
  for (const char* png : { "sweep_success.png", "sweep_steps.png" })
    EXPECT_GT(fs::file_size(fs::path(out) / png), 10000u) << png;
}

TEST_F(TerrainSweepCli, BadInputExitsTwoNamingIt)
{
  const std::string out = (dir_ / "out").string();
  auto r = sweep({ "--out", out, "--sweep", file("bad.yaml", "axes: {frction: [0.3]}\n") });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean 'friction'"), std::string::npos) << r.err;
  r = sweep({ "--out", out, "--sweep", file("ok.yaml", "axes: {friction: [0.3]}\n"), "--policy", "greedy" });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("greedy"), std::string::npos) << r.err;
  r = sweep({ "--out", out, "--sweep", (dir_ / "ok.yaml").string(), "--checkpoint", (dir_ / "none.pt").string() });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.pt"), std::string::npos) << r.err;
  r = sweep({ "--out", out, "--sweep", (dir_ / "ok.yaml").string(), "--policy", "heuristic", "--policy", "heuristic" });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("twice"), std::string::npos) << r.err;
  // Training ranges are not a sweep's: refused, not ignored.
  r = sweep({ "--out", out, "--sweep", (dir_ / "ok.yaml").string(), "--policy", "heuristic", "--overrides",
              kSource + "/config/randomised.yaml" });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("terrain_randomisation"), std::string::npos) << r.err;
  // A policy of another observation than the task's is refused naming both.
  r = sweep({ "--out", out, "--sweep", (dir_ / "ok.yaml").string(), "--policy", "checkpoint", "--checkpoint",
              kSource + "/models/best.pt", "--overrides", file("history.yaml", "task: {observation: history}\n") });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trained on the observation 'paper': expected 'history'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fs::path(out) / "sweep.csv"));
}

}  // namespace
