// The paper's training, pinned: seed 1 on mud with the shipped config writes, step for step, the steps.csv
// recorded in test/data/ (the default physics model; the previous one as recorded at 9ae858c). It covers the physics,
// the task, exploration, the replay warm-up and 200 gradient steps, so a refactoring that changes any
// action, reward, epsilon, loss or Q-value fails here. A deliberate model change regenerates the file.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "agent_test_util.h"
#include "snake_ddqn/agent/trainer.h"
#include "snake_ddqn/rl/run_config.h"
#include "snake_ddqn/rl/snake_task.h"

namespace
{
using namespace snake_ddqn;

std::string fileText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Trains seed 1 on mud for 7 episodes with the shipped config and physics model `model` ("" = the default)
/// and compares its steps.csv byte for byte with test/data/`recorded`.
void expectRecordedRun(const std::string& model, const std::string& recorded)
{
  test::TempDir dir("reference_run");
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.model = model;
  sources.overrides = YAML::Load("{training: {episodes: 7, seed: 1, output_dir: '" + dir.path() + "'}}");
  sources.overrides_source = "test";
  const RunConfig run = loadRunConfig(sources);
  ASSERT_FALSE(run.training.overlap_physics) << "the default is the sequential loop";

  SnakeTask task(run.task, run.snake, run.gaits, run.terrain);
  Trainer trainer(run.agent, run.training, task);
  trainer.run();
  ASSERT_EQ(trainer.episode(), 7);
  EXPECT_EQ(trainer.totalSteps(), 700);
  EXPECT_GT(trainer.gradientSteps(), 0);

  const std::string expected = fileText(std::string(SNAKE_DDQN_SOURCE_DIR) + "/test/data/" + recorded);
  ASSERT_FALSE(expected.empty());
  // Byte for byte: the same numbers printed the same way.
  EXPECT_TRUE(fileText(dir.file("steps.csv")) == expected) << "steps.csv differs from " << recorded;
}

TEST(ReferenceRun, SevenEpisodesOfSeedOneOnMudAreTheRecordedOnes)
{
  expectRecordedRun("", "steps_seed1_mud_7_episodes.csv");
}

TEST(ReferenceRun, ThePreviousModelStillGivesTheRunRecordedBeforeTheModelChange)
{
  // Recorded at 9ae858c with the 240 Hz model, the default then: selecting it must reproduce that run exactly.
  expectRecordedRun("box_240hz", "steps_seed1_mud_7_episodes_box_240hz.csv");
}

}  // namespace
