// The paper's training, pinned: seed 1 on mud with the shipped config writes, step for step, the steps.csv
// recorded in test/data/ (the default physics model; the previous one as recorded at 9ae858c). It covers the
// physics, the task, exploration, the replay warm-up and 200 gradient steps, so a refactoring that changes any
// action, reward, epsilon, loss or Q-value fails here. A deliberate model change regenerates the file.
//
// What is pinned exactly and what to a tolerance (docs/reproducibility.md has the measurements):
// - step, episode, action, reward and epsilon are the same text on every CPU: the physics runs Bullet's
//   and our scalar code, which no CPU-dependent kernel touches, and every action is the same.
// - loss and max_q come out of libtorch, whose matrix products (OpenBLAS) and vector kernels (ATen) are
//   picked for the CPU at run time and sum in another order. Run by hand under every kernel one AMD Zen 4
//   can run (OPENBLAS_CORETYPE Haswell, Zen, SkylakeX, Prescott; ATEN_CPU_CAPABILITY default, avx2), the
//   record's losses and Q-values differ by at most 7.7e-6 (1e-4 relative only on values near zero): at
//   most 3.4% of the tolerance below, which is thus about 30 times the largest difference measured, so it
//   holds on CPUs whose kernels were not measured. It is still far tighter than a change to the learning:
//   the same run with a learning rate 0.1% higher fails it (tested below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "agent_test_util.h"
#include "learning_tolerance.h"
#include "snake_ddqn/agent/trainer.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace
{
using namespace snake_ddqn;

using test::learningTolerance;

std::vector<std::vector<std::string>> csvRows(const std::string& text)
{
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : test::splitLines(text))
  {
    if (line.empty())
      continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');)
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// How a steps.csv compares with a record: the first row and column of an exact mismatch, the largest
/// relative difference of the learning's columns.
struct RecordComparison
{
  std::string first_exact_mismatch;  ///< "" when every exactly pinned cell agrees
  std::string first_learning_mismatch;  ///< "" when loss and max_q agree within the tolerance
  double max_learning_relative = 0.0;
  double max_learning_absolute = 0.0;
  double max_tolerance_share = 0.0;  ///< the largest difference as a share of its cell's tolerance
};

bool isLearningColumn(const std::string& name)
{
  return name == "loss" || name == "max_q";
}

RecordComparison compareWithRecord(const std::string& written, const std::string& recorded)
{
  RecordComparison out;
  const auto got = csvRows(written);
  const auto want = csvRows(recorded);
  if (got.empty() || want.empty() || got.size() != want.size() || got[0] != want[0])
  {
    out.first_exact_mismatch = "header or row count (" + std::to_string(got.size()) + " rows, recorded " +
                               std::to_string(want.size()) + ")";
    return out;
  }
  const std::vector<std::string>& header = want[0];
  for (std::size_t r = 1; r < want.size(); ++r)
  {
    if (got[r].size() != header.size() || want[r].size() != header.size())
    {
      out.first_exact_mismatch = "row " + std::to_string(r) + ": cell count";
      return out;
    }
    for (std::size_t c = 0; c < header.size(); ++c)
    {
      const std::string where = "row " + std::to_string(r) + " " + header[c] + ": " + got[r][c] + ", recorded " +
                                want[r][c];
      if (!isLearningColumn(header[c]))
      {
        if (got[r][c] != want[r][c] && out.first_exact_mismatch.empty())
          out.first_exact_mismatch = where;
        continue;
      }
      if (got[r][c] == want[r][c])
        continue;
      const double a = std::stod(got[r][c]);
      const double b = std::stod(want[r][c]);
      const double difference = std::fabs(a - b);
      const double scale = std::max(std::fabs(a), std::fabs(b));
      if (scale > 0.0)
        out.max_learning_relative = std::max(out.max_learning_relative, difference / scale);
      out.max_learning_absolute = std::max(out.max_learning_absolute, difference);
      const double tolerance = learningTolerance(a, b);
      out.max_tolerance_share = std::max(out.max_tolerance_share, difference / tolerance);
      const bool within = difference <= tolerance;
      if (!within && out.first_learning_mismatch.empty())
        out.first_learning_mismatch = where;
    }
  }
  return out;
}

/// Trains seed 1 on mud for 7 episodes with the shipped config and physics model `model` ("" = the default),
/// `learning_rate_factor` times the configured learning rate, and returns its steps.csv.
std::string sevenEpisodes(const std::string& model, double learning_rate_factor = 1.0)
{
  test::TempDir dir("reference_run");
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.model = model;
  sources.overrides = YAML::Load("{training: {episodes: 7, seed: 1, output_dir: '" + dir.path() + "'}}");
  sources.overrides_source = "test";
  RunConfig run = loadRunConfig(sources);
  EXPECT_FALSE(run.training.overlap_physics) << "the default is the sequential loop";
  run.agent.learning_rate *= learning_rate_factor;

  SnakeTask task(run.task, run.snake, run.gaits, run.terrain);
  Trainer trainer(run.agent, run.training, task);
  trainer.run();
  EXPECT_EQ(trainer.episode(), 7);
  EXPECT_EQ(trainer.totalSteps(), 700);
  EXPECT_GT(trainer.gradientSteps(), 0);
  return test::readFile(dir.file("steps.csv"));
}

std::string recorded(const std::string& file)
{
  const std::string text = test::readFile(std::string(SNAKE_DDQN_SOURCE_DIR) + "/test/data/" + file);
  EXPECT_FALSE(text.empty()) << file;
  return text;
}

void expectRecordedRun(const std::string& model, const std::string& record_file)
{
  const RecordComparison comparison = compareWithRecord(sevenEpisodes(model), recorded(record_file));
  EXPECT_EQ(comparison.first_exact_mismatch, "") << "steps.csv differs from " << record_file;
  EXPECT_EQ(comparison.first_learning_mismatch, "")
      << "steps.csv's learning differs from " << record_file << " beyond the cross-CPU tolerance";
  // The measured difference, for the reproducibility notes.
  std::cout << "[reference run] " << record_file << ": loss and max_q differ by at most "
            << comparison.max_learning_relative << " relative, " << comparison.max_learning_absolute
            << " absolute, " << comparison.max_tolerance_share << " of the tolerance\n";
}

TEST(ReferenceRun, SevenEpisodesOfSeedOneOnMudAreTheRecordedOnes)
{
  expectRecordedRun("", "steps_seed1_mud_7_episodes.csv");
}

TEST(ReferenceRun, ThePreviousModelStillGivesTheRunRecordedBeforeTheModelChange)
{
  // Recorded at 9ae858c with the 240 Hz model, the default then: selecting it must reproduce that run.
  expectRecordedRun("box_240hz", "steps_seed1_mud_7_episodes_box_240hz.csv");
}

TEST(ReferenceRun, TheToleranceCatchesASmallChangeOfTheLearning)
{
  // The same run with a learning rate 0.1% higher: its actions are those of the record for a while, but
  // its losses and Q-values are not within the tolerance.
  const RecordComparison comparison =
      compareWithRecord(sevenEpisodes("", 1.001), recorded("steps_seed1_mud_7_episodes.csv"));
  EXPECT_NE(comparison.first_exact_mismatch + comparison.first_learning_mismatch, "");
  EXPECT_GT(comparison.max_learning_relative, 1e-3);
  std::cout << "[reference run] learning rate x 1.001: first exact mismatch '" << comparison.first_exact_mismatch
            << "', first learning mismatch '" << comparison.first_learning_mismatch << "', largest relative difference "
            << comparison.max_learning_relative << "\n";
}

TEST(ReferenceRun, TheComparisonPinsActionsAndRewardsExactly)
{
  const std::string record = "step,episode,action,reward,epsilon,loss,max_q\n1,1,2,-3.78316909,1,nan,0.0341822281\n";
  EXPECT_EQ(compareWithRecord(record, record).first_exact_mismatch, "");
  const RecordComparison other_action =
      compareWithRecord("step,episode,action,reward,epsilon,loss,max_q\n1,1,1,-3.78316909,1,nan,0.0341822281\n", record);
  EXPECT_NE(other_action.first_exact_mismatch.find("action"), std::string::npos) << other_action.first_exact_mismatch;
  const RecordComparison other_reward =
      compareWithRecord("step,episode,action,reward,epsilon,loss,max_q\n1,1,2,-3.78316908,1,nan,0.0341822281\n", record);
  EXPECT_NE(other_reward.first_exact_mismatch.find("reward"), std::string::npos);
  // max_q 3e-7 relative off (the measured cross-kernel size) passes; 1e-3 off does not.
  EXPECT_EQ(compareWithRecord("step,episode,action,reward,epsilon,loss,max_q\n1,1,2,-3.78316909,1,nan,0.0341822291\n",
                              record)
                .first_learning_mismatch,
            "");
  EXPECT_NE(compareWithRecord("step,episode,action,reward,epsilon,loss,max_q\n1,1,2,-3.78316909,1,nan,0.0342\n", record)
                .first_learning_mismatch,
            "");
  EXPECT_NE(compareWithRecord(record + "2,1,0,-4.2916878,0.999955,nan,0.0341822281\n", record).first_exact_mismatch, "");
}

}  // namespace
