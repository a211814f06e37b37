// snake_evaluate run as a process: an ensemble (--checkpoint repeated) of one policy file twice acts as that file
// alone, episode for episode (the mean of two equal Q vectors is that vector, exactly); a member that does not fit
// the task is refused by name with exit status 2 (bad configuration).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "process_util.h"

namespace
{
namespace fs = std::filesystem;
const std::string kSource = SNAKE_DDQN_SOURCE_DIR;

class SnakeEvaluateCli : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("snake_ddqn_test_evaluate_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// An episodes CSV without its wall_time column (the one that differs from run to run).
  static std::string episodesWithoutWallTime(const fs::path& path)
  {
    std::ifstream in(path);
    std::string line, text;
    int wall_column = -1;
    while (std::getline(in, line))
    {
      std::istringstream fields(line);
      std::string field, kept;
      for (int column = 0; std::getline(fields, field, ','); ++column)
      {
        if (wall_column < 0 && field == "wall_time")
          wall_column = column;
        if (column != wall_column)
          kept += field + ",";
      }
      text += kept + "\n";
    }
    EXPECT_GE(wall_column, 0) << path << " has no wall_time column";
    return text;
  }
  /// Three episodes of the checkpoint policy on mud into OUT = dir_/out, with `checkpoints` (--checkpoint each).
  snake_ddqn::test::ProcessResult evaluate(const std::string& out, const std::vector<std::string>& checkpoints) const
  {
    std::vector<std::string> args = { SNAKE_EVALUATE_EXECUTABLE, "--out", (dir_ / out).string(), "--terrain", "mud",
                                      "--policy", "checkpoint", "--episodes", "3" };
    for (const std::string& c : checkpoints)
    {
      args.push_back("--checkpoint");
      args.push_back(c);
    }
    return snake_ddqn::test::runProcess(args, 300.0);
  }

  fs::path dir_;
};

TEST_F(SnakeEvaluateCli, AnEnsembleOfOnePolicyTwiceActsAsThatPolicy)
{
  const std::string model = kSource + "/models/best.pt";
  const auto alone = evaluate("alone", { model });
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const auto twice = evaluate("twice", { model, model });
  ASSERT_EQ(twice.exit_code, 0) << twice.err;
  const std::string episodes = episodesWithoutWallTime(dir_ / "alone/checkpoint/mud_episodes.csv");
  EXPECT_NE(episodes.find("\nmud,checkpoint,3,"), std::string::npos) << episodes;  // three episodes were run
  EXPECT_EQ(episodesWithoutWallTime(dir_ / "twice/checkpoint/mud_episodes.csv"), episodes);
}

TEST_F(SnakeEvaluateCli, AMemberThatDoesNotFitTheTaskIsNamed)
{
  // models/obstacles.pt sees the obstacle task's six rows, not the paper's task of this run.
  const std::string misfit = kSource + "/models/obstacles.pt";
  const auto r = evaluate("misfit", { kSource + "/models/best.pt", misfit });
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;  // bad configuration, as for one checkpoint
  EXPECT_NE(r.err.find("trained on the observation 'obstacles': expected 'paper'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(misfit + ": "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "misfit/checkpoint/mud_episodes.csv"));
}

}  // namespace
