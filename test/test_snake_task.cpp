// The paper's task on the Bullet snake: config/task.yaml, random starts and goals, Eq. 12 rewards, terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
namespace
{
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/";

class SnakeTaskTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    snake_ = loadSnakeConfig(kConfigDir + "snake.yaml");
    gaits_ = loadGaitConfig(kConfigDir + "gaits.yaml");
    terrain_ = TerrainLibrary::load(kConfigDir + "terrains.yaml").get("mud");
  }
  SnakeConfig snake_;
  GaitConfig gaits_;
  TerrainConfig terrain_;
};

std::string errorOf(const std::string& yaml)
{
  try
  {
    taskConfigFromYaml(parseYamlText(yaml, "task.yaml"), "task.yaml");
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

TEST(TaskConfig, ShippedFileIsThePapersArena)
{
  const TaskConfig c = loadTaskConfig(kConfigDir + "task.yaml");
  EXPECT_DOUBLE_EQ(c.arena_length, 6.0);
  EXPECT_DOUBLE_EQ(c.arena_width, 4.0);
  EXPECT_DOUBLE_EQ(c.goal_radius, 1.0);
  EXPECT_DOUBLE_EQ(c.goal_reward, 100.0);
  EXPECT_DOUBLE_EQ(c.beta_penalty_scale, 20.0);
  EXPECT_DOUBLE_EQ(c.min_goal_distance, 2.0);
}

TEST(TaskConfig, BadValuesAreNamed)
{
  std::string e = errorOf("goal_radius: 0");
  EXPECT_NE(e.find("'goal_radius'"), std::string::npos) << e;
  e = errorOf("min_goal_distance: 9");  // longer than the usable diagonal
  EXPECT_NE(e.find("'min_goal_distance'"), std::string::npos) << e;
  EXPECT_NE(e.find("'9'"), std::string::npos) << e;
  e = errorOf("start_margin: 2.5");  // wider than half the 4 m arena
  EXPECT_NE(e.find("'start_margin'"), std::string::npos) << e;
  e = errorOf("goal_radus: 1");
  EXPECT_NE(e.find("did you mean 'goal_radius'"), std::string::npos) << e;
  EXPECT_EQ(errorOf("arena_length: 6"), "");
}

TEST_F(SnakeTaskTest, ResetPlacesStartAndGoalInsideTheArena)
{
  const TaskConfig config;
  SnakeTask task(config, snake_, gaits_, terrain_);
  EXPECT_EQ(task.encoder()->codeCount(), 1);  // the beta bin
  EXPECT_EQ(task.encoder()->codeRange(), 121);
  EXPECT_EQ(task.encoder()->rowReplicatedCodes(), 121);
  EXPECT_EQ(task.actionCount(), 3);
  for (std::uint64_t seed = 1; seed <= 30; ++seed)
  {
    const Observation observation = task.reset(seed);
    ASSERT_EQ(observation.size(), 1);
    const int bin = observation[0];
    const SnakeWorld& w = task.simulator().world();
    EXPECT_LE(std::abs(w.headX()), 2.5 + 1e-6);
    EXPECT_LE(std::abs(w.headY()), 1.5 + 1e-6);
    EXPECT_LE(std::abs(task.goalX()), 2.5);
    EXPECT_LE(std::abs(task.goalY()), 1.5);
    EXPECT_GE(task.distanceToGoal(), 2.0);
    EXPECT_EQ(bin, betaToBin(task.beta()));
    EXPECT_EQ(task.observe(), observation);
    EXPECT_NEAR(task.beta(), computeBeta(w.headX(), w.headY(), w.headYaw(), task.goalX(), task.goalY()), 1e-12);
    EXPECT_DOUBLE_EQ(task.simTime(), 0.0);
    const EnvironmentInfo info = task.info();
    EXPECT_EQ(info.sim_time, 0.0);
    EXPECT_EQ(info.beta_deg, task.beta());
    EXPECT_EQ(info.goal_distance, task.distanceToGoal());
  }
}

TEST_F(SnakeTaskTest, SameSeedSameEpisode)
{
  SnakeTask a(TaskConfig(), snake_, gaits_, terrain_);
  SnakeTask b(TaskConfig(), snake_, gaits_, terrain_);
  EXPECT_EQ(a.reset(77), b.reset(77));
  EXPECT_EQ(a.goalX(), b.goalX());
  for (int action : { 0, 1, 2 })
  {
    const StepResult ra = a.step(action);
    const StepResult rb = b.step(action);
    EXPECT_EQ(ra.next_observation, rb.next_observation);
    EXPECT_EQ(ra.reward, rb.reward);
  }
  a.reset(78);
  b.reset(79);
  EXPECT_TRUE(a.goalX() != b.goalX() || a.goalY() != b.goalY());
}

TEST_F(SnakeTaskTest, StepRewardIsEq12OfTheNewState)
{
  SnakeTask task(TaskConfig(), snake_, gaits_, terrain_);
  task.reset(5);
  for (int action : { 0, 1, 2, 0 })
  {
    const StepResult r = task.step(action);
    ASSERT_FALSE(r.failed);
    if (r.terminated)
      break;
    EXPECT_FALSE(r.truncated);  // the step limit is the trainer's
    EXPECT_NEAR(r.reward, -1.0 - std::abs(task.beta() / 20.0), 1e-12);
    EXPECT_EQ(r.next_observation, Observation(betaToBin(task.beta())));
    EXPECT_GT(r.reward, -10.0 - 1e-9);
  }
  EXPECT_NEAR(task.simTime(), 4 * gaits_.action_duration, 0.05);
  EXPECT_THROW(task.step(3), std::out_of_range);
  EXPECT_THROW(task.step(-1), std::out_of_range);
}

TEST_F(SnakeTaskTest, WithinGoalRadiusIsTerminalWithTheGoalReward)
{
  TaskConfig config;
  config.goal_radius = 7.5;  // the goal is always within reach: the first step ends the episode
  SnakeTask task(config, snake_, gaits_, terrain_);
  task.reset(3);
  const StepResult r = task.step(0);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_DOUBLE_EQ(r.reward, 100.0);
}

TEST_F(SnakeTaskTest, TheHistoryObservationShowsWhatTheLastActionDid)
{
  TaskConfig config;
  config.observation = TaskObservation::HISTORY;
  SnakeTask task(config, snake_, gaits_, terrain_);
  SnakeTask paper(TaskConfig(), snake_, gaits_, terrain_);
  EXPECT_EQ(task.encoder()->name(), "history");
  EXPECT_EQ(paper.encoder()->name(), "paper");
  EXPECT_EQ(task.encoder()->codeCount(), 6);
  EXPECT_EQ(task.encoder()->rowReplicatedCodes(), 0);  // rows differ: the agent's general path

  const Observation first = task.reset(5);
  paper.reset(5);
  const int bin = betaToBin(task.beta());
  // Before the first step: no advance (60), no action (0), no turn (60).
  EXPECT_EQ(first, Observation({ bin, bin, bin, 60, 0, 60 }));
  for (int action : { 0, 1, 2 })
  {
    const double beta_before = task.beta();
    const double distance_before = task.distanceToGoal();
    const StepResult r = task.step(action);
    const StepResult r_paper = paper.step(action);
    ASSERT_FALSE(r.failed);
    // The same physics and reward as the paper's task; only the observation differs.
    EXPECT_EQ(r.reward, r_paper.reward);
    const int b = betaToBin(task.beta());
    const double advance_columns = (distance_before - task.distanceToGoal()) / 0.005;
    const double turn_columns = wrapDegrees(task.beta() - beta_before) / 1.0;
    const auto clamp = [](double code) { return std::max(0, std::min(120, static_cast<int>(std::lround(code)))); };
    const int action_codes[] = { 20, 60, 100 };
    EXPECT_EQ(r.next_observation,
              Observation({ b, b, b, clamp(60 + advance_columns), action_codes[action], clamp(60 + turn_columns) }))
        << "action " << action;
    EXPECT_EQ(task.observe(), r.next_observation);
    if (r.terminated)
      break;
  }
}

TEST(TaskConfig, TheObservationIsNamed)
{
  EXPECT_EQ(taskConfigFromYaml(parseYamlText("observation: history", "t"), "t").observation,
            TaskObservation::HISTORY);
  EXPECT_EQ(TaskConfig().observation, TaskObservation::PAPER);
  const std::string e = errorOf("observation: histroy");
  EXPECT_NE(e.find("'observation'"), std::string::npos) << e;
  EXPECT_NE(e.find("history"), std::string::npos) << e;
}

}  // namespace
}  // namespace snake_ddqn
