// The evaluator: baseline policies, episode bookkeeping, the Table II summary and the CSV files, on a small
// hand-computable environment (no physics).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/sim/gait_generator.h"

using snake_ddqn::EnvironmentInfo;
using snake_ddqn::EpisodeOutcome;
using snake_ddqn::EvaluationConfig;
using snake_ddqn::Evaluator;
using snake_ddqn::Observation;
using snake_ddqn::StepResult;

namespace
{
constexpr int kLeft = static_cast<int>(snake_ddqn::Gait::LEFT_SERPENTINE);
constexpr int kRight = static_cast<int>(snake_ddqn::Gait::RIGHT_SERPENTINE);
constexpr int kStraight = static_cast<int>(snake_ddqn::Gait::RECTILINEAR);

/// A toy goal-reaching task: the goal starts at distance 5 and bearing beta0 = +-60 deg (sign from the
/// seed); a turn changes beta by 30 deg towards its side, going straight with |beta| < 45 moves 1 unit closer.
/// Terminal below distance 1.5 (reward 100); else reward -1 per step. 1 s of simulated time per step.
class ToyTask : public snake_ddqn::Environment
{
public:
  Observation reset(std::uint64_t seed) override
  {
    beta_ = (seed % 2 == 0) ? 60.0 : -60.0;
    distance_ = 5.0;
    time_ = 0.0;
    ++resets_;
    last_seed_ = seed;
    return observe();
  }
  StepResult step(int action) override
  {
    // Left turns the heading left, so the goal's bearing decreases (beta = theta - yaw).
    if (action == kLeft)
      beta_ -= 30.0;
    else if (action == kRight)
      beta_ += 30.0;
    else if (std::abs(beta_) < 45.0)
      distance_ -= 1.0;
    time_ += 1.0;
    StepResult result;
    result.terminated = distance_ < 1.5;
    result.reward = result.terminated ? 100.0 : -1.0;
    result.failed = fail_on_step_ > 0 && ++steps_ >= fail_on_step_;
    result.next_observation = observe();
    return result;
  }
  Observation observe() const override { return Observation(static_cast<int>(std::floor(beta_ / 3.0 + 60.0))); }
  std::shared_ptr<const snake_ddqn::ObservationEncoder> encoder() const override
  {
    return snake_ddqn::betaBinEncoder();
  }
  int actionCount() const override { return 3; }
  /// beta, the clock and the distance, unless report_info_ is false.
  EnvironmentInfo info() const override
  {
    EnvironmentInfo info;
    if (report_info_)
    {
      info.beta_deg = beta_;
      info.sim_time = time_;
      info.goal_distance = distance_;
    }
    return info;
  }

  double beta_ = 0.0;
  double distance_ = 0.0;
  double time_ = 0.0;
  int resets_ = 0;
  int fail_on_step_ = 0;
  int steps_ = 0;
  std::uint64_t last_seed_ = 0;
  bool report_info_ = true;
};

EnvironmentInfo withBeta(double beta_deg)
{
  EnvironmentInfo info;
  info.beta_deg = beta_deg;
  return info;
}
}  // namespace

TEST(HeuristicPolicy, TurnsTowardsTheGoalOutsideTheDeadBand)
{
  snake_ddqn::HeuristicPolicy policy(10.0);
  EXPECT_EQ(policy.selectAction(Observation(0), withBeta(10.5)), kLeft);
  EXPECT_EQ(policy.selectAction(Observation(0), withBeta(-10.5)), kRight);
  EXPECT_EQ(policy.selectAction(Observation(0), withBeta(10.0)), kStraight);
  EXPECT_EQ(policy.selectAction(Observation(0), withBeta(-3.0)), kStraight);
  EXPECT_EQ(policy.name(), "heuristic");
  EXPECT_THROW(snake_ddqn::HeuristicPolicy(-1.0), snake_ddqn::ConfigError);
}

TEST(RandomPolicy, IsReproduciblePerEpisodeSeedAndCoversAllActions)
{
  snake_ddqn::RandomPolicy a(3);
  snake_ddqn::RandomPolicy b(3);
  a.beginEpisode(7);
  b.beginEpisode(7);
  int counts[3] = { 0, 0, 0 };
  for (int i = 0; i < 300; ++i)
  {
    const int action = a.selectAction(Observation{}, EnvironmentInfo{});
    ASSERT_EQ(action, b.selectAction(Observation{}, EnvironmentInfo{}));
    ASSERT_GE(action, 0);
    ASSERT_LT(action, 3);
    ++counts[action];
  }
  for (int count : counts)
    EXPECT_GT(count, 50);
}

TEST(EpisodeSeed, DiffersPerEpisodeAndIsAFunctionOfSeedAndIndex)
{
  EXPECT_EQ(snake_ddqn::episodeSeed(5, 3), snake_ddqn::episodeSeed(5, 3));
  EXPECT_NE(snake_ddqn::episodeSeed(5, 3), snake_ddqn::episodeSeed(5, 4));
  EXPECT_NE(snake_ddqn::episodeSeed(5, 3), snake_ddqn::episodeSeed(6, 3));
}

TEST(Evaluator, HeuristicReachesTheToyGoalInTheHandComputedSteps)
{
  ToyTask task;
  snake_ddqn::HeuristicPolicy policy(10.0);
  EvaluationConfig config;
  config.episodes = 4;
  config.max_episode_steps = 20;
  Evaluator evaluator(task, policy, config);
  std::vector<int> seen;
  const auto outcomes = evaluator.run([&seen](const EpisodeOutcome& o) { seen.push_back(o.episode); });
  ASSERT_EQ(outcomes.size(), 4u);
  EXPECT_EQ(seen, (std::vector<int>{ 1, 2, 3, 4 }));
  for (const auto& outcome : outcomes)
  {
    // |beta| 60 -> 30 -> 0 in two turns, then 5 -> 4 -> 3 -> 2 -> 1 (< 1.5) in four straight steps.
    EXPECT_TRUE(outcome.reached_goal);
    EXPECT_FALSE(outcome.failed);
    EXPECT_EQ(outcome.steps, 6);
    EXPECT_DOUBLE_EQ(outcome.reward, -5.0 + 100.0);
    EXPECT_DOUBLE_EQ(outcome.sim_time, 6.0);
    EXPECT_DOUBLE_EQ(outcome.final_distance, 1.0);
    EXPECT_GE(outcome.wall_time, 0.0);
    EXPECT_EQ(outcome.seed, snake_ddqn::episodeSeed(config.seed, outcome.episode - 1));
  }
  const auto summary = snake_ddqn::summarize(outcomes);
  EXPECT_EQ(summary.episodes, 4);
  EXPECT_EQ(summary.successes, 4);
  EXPECT_DOUBLE_EQ(summary.efficiency, 1.0);
  EXPECT_DOUBLE_EQ(summary.mean_reward, 95.0);
  EXPECT_DOUBLE_EQ(summary.mean_steps, 6.0);
  EXPECT_DOUBLE_EQ(summary.mean_success_steps, 6.0);
  EXPECT_DOUBLE_EQ(summary.total_sim_time, 24.0);
}

TEST(Evaluator, ThePolicySeesTheObservationAndTheEnvironmentInfo)
{
  ToyTask task;
  std::vector<Observation> seen;
  std::vector<double> seen_beta;
  snake_ddqn::FunctionPolicy policy("spy", [&](const Observation& o, const EnvironmentInfo& info) {
    seen.push_back(o);
    seen_beta.push_back(info.beta_deg.value_or(1000.0));
    return kLeft;
  });
  EvaluationConfig config;
  config.episodes = 1;
  config.max_episode_steps = 2;
  Evaluator evaluator(task, policy, config);
  evaluator.runEpisode(1);
  // beta = +-60 lies in bin 80 ([60, 63)) or 40 ([-60, -57)); a left turn lowers beta by 30 (bin -10).
  ASSERT_EQ(seen.size(), 2u);
  const bool plus = seen_beta[0] == 60.0;
  EXPECT_TRUE(plus || seen_beta[0] == -60.0) << seen_beta[0];
  EXPECT_EQ(seen[0], Observation(plus ? 80 : 40));
  EXPECT_EQ(seen[1], Observation(plus ? 70 : 30));
  EXPECT_EQ(seen_beta[1], seen_beta[0] - 30.0);
}

TEST(Evaluator, WithoutEnvironmentInfoTheHeuristicSteersByTheBinCentre)
{
  // beta = 60 lies in bin 80 ([60, 63)), centre 61.5; bin 40 ([-60, -57)) has centre -58.5.
  snake_ddqn::HeuristicPolicy policy(60.0);
  EXPECT_EQ(policy.selectAction(Observation(80), withBeta(60.0)), kStraight);
  EXPECT_EQ(policy.selectAction(Observation(80), EnvironmentInfo{}), kLeft);
  EXPECT_EQ(policy.selectAction(Observation(40), EnvironmentInfo{}), kStraight);
  EXPECT_EQ(snake_ddqn::HeuristicPolicy(58.0).selectAction(Observation(40), EnvironmentInfo{}), kRight);
  // Neither the clock nor the distance: simulated time 0 and final distance NaN.
  ToyTask task;
  task.report_info_ = false;
  EvaluationConfig config;
  config.episodes = 1;
  config.max_episode_steps = 3;
  const EpisodeOutcome outcome = Evaluator(task, policy, config).runEpisode(1);
  EXPECT_EQ(outcome.steps, 3);
  EXPECT_EQ(outcome.sim_time, 0.0);
  EXPECT_TRUE(std::isnan(outcome.final_distance));
}

TEST(Evaluator, ASeededEpisodeStartsFromThatSeed)
{
  ToyTask task;
  snake_ddqn::HeuristicPolicy policy(10.0);
  EvaluationConfig config;
  Evaluator evaluator(task, policy, config);
  const EpisodeOutcome outcome = evaluator.runSeededEpisode(12345);
  EXPECT_EQ(task.last_seed_, 12345u);
  EXPECT_EQ(outcome.seed, 12345u);
  EXPECT_EQ(outcome.episode, 0);
  EXPECT_TRUE(outcome.reached_goal);
  EXPECT_EQ(outcome.steps, 6);
}

TEST(Evaluator, TruncatesAtTheStepLimitAndCountsItAsAFailureToReach)
{
  ToyTask task;
  snake_ddqn::FunctionPolicy policy("always_left", [](const Observation&, const EnvironmentInfo&) { return kLeft; });
  EvaluationConfig config;
  config.episodes = 2;
  config.max_episode_steps = 7;
  Evaluator evaluator(task, policy, config);
  const auto outcomes = evaluator.run();
  const auto summary = snake_ddqn::summarize(outcomes);
  EXPECT_EQ(summary.successes, 0);
  EXPECT_DOUBLE_EQ(summary.efficiency, 0.0);
  EXPECT_DOUBLE_EQ(summary.mean_steps, 7.0);
  EXPECT_DOUBLE_EQ(summary.mean_reward, -7.0);
  EXPECT_TRUE(std::isnan(summary.mean_success_steps));
}

TEST(Evaluator, APhysicsBlowUpEndsTheEpisodeAsFailed)
{
  ToyTask task;
  task.fail_on_step_ = 2;
  snake_ddqn::HeuristicPolicy policy(10.0);
  EvaluationConfig config;
  config.episodes = 1;
  Evaluator evaluator(task, policy, config);
  const auto outcome = evaluator.runEpisode(1);
  EXPECT_TRUE(outcome.failed);
  EXPECT_FALSE(outcome.reached_goal);
  EXPECT_EQ(outcome.steps, 2);
  EXPECT_EQ(snake_ddqn::summarize({ outcome }).failures, 1);
}

TEST(Evaluator, StopsBetweenEpisodesWhenAsked)
{
  ToyTask task;
  snake_ddqn::HeuristicPolicy policy(10.0);
  EvaluationConfig config;
  config.episodes = 10;
  Evaluator evaluator(task, policy, config);
  int done = 0;
  const auto outcomes =
      evaluator.run([&done](const EpisodeOutcome&) { ++done; }, [&done] { return done >= 3; });
  EXPECT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(task.resets_, 3);
}

TEST(Evaluator, AStopWithinAnEpisodeDropsThatEpisode)
{
  ToyTask task;
  snake_ddqn::FunctionPolicy policy("always_left", [](const Observation&, const EnvironmentInfo&) { return kLeft; });
  EvaluationConfig config;
  config.episodes = 5;
  config.max_episode_steps = 10;
  Evaluator evaluator(task, policy, config);
  int checks = 0;
  // 10 steps per episode: the 15th check falls in the middle of episode 2 (1 check before each episode).
  const auto outcomes = evaluator.run({}, [&checks] { return ++checks >= 15; });
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].interrupted);
  EXPECT_EQ(outcomes[0].steps, 10);
  EXPECT_EQ(task.resets_, 2);
}

TEST(Evaluator, SameSeedSameEpisodesForEveryPolicy)
{
  ToyTask a;
  ToyTask b;
  snake_ddqn::HeuristicPolicy heuristic(10.0);
  snake_ddqn::RandomPolicy random(3);
  EvaluationConfig config;
  config.episodes = 3;
  config.seed = 99;
  Evaluator(a, heuristic, config).runEpisode(3);
  Evaluator(b, random, config).runEpisode(3);
  EXPECT_EQ(a.last_seed_, b.last_seed_);
}

TEST(Evaluator, RejectsAnActionOutsideTheActionSpace)
{
  ToyTask task;
  snake_ddqn::FunctionPolicy policy("bad", [](const Observation&, const EnvironmentInfo&) { return 3; });
  EvaluationConfig config;
  Evaluator evaluator(task, policy, config);
  EXPECT_THROW(evaluator.runEpisode(1), std::logic_error);
}

TEST(Evaluator, RejectsABadConfig)
{
  ToyTask task;
  snake_ddqn::HeuristicPolicy policy(10.0);
  EvaluationConfig config;
  config.episodes = 0;
  EXPECT_THROW(Evaluator(task, policy, config), snake_ddqn::ConfigError);
  config.episodes = 1;
  config.max_episode_steps = 0;
  EXPECT_THROW(Evaluator(task, policy, config), snake_ddqn::ConfigError);
}

TEST(MakeBaselinePolicy, KnowsHeuristicAndRandomOnly)
{
  EXPECT_EQ(snake_ddqn::makeBaselinePolicy("heuristic", 3, 5.0)->name(), "heuristic");
  EXPECT_EQ(snake_ddqn::makeBaselinePolicy("random", 3, 5.0)->name(), "random");
  EXPECT_THROW(snake_ddqn::makeBaselinePolicy("checkpoint", 3, 5.0), snake_ddqn::ConfigError);
}

TEST(EvaluationCsv, WritesOneRowPerEpisodeAndASummaryRow)
{
  const auto dir = std::filesystem::temp_directory_path() / ("snake_ddqn_test_evaluator_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  EpisodeOutcome a;
  a.episode = 1;
  a.reached_goal = true;
  a.steps = 12;
  a.reward = 80.5;
  EpisodeOutcome b;
  b.episode = 2;
  b.steps = 100;
  b.reward = -300.0;
  const auto summary = snake_ddqn::summarize({ a, b });
  snake_ddqn::writeEvaluationCsv(dir.string(), "mud", "mud", "heuristic", { a, b }, summary);

  std::ifstream episodes(dir / "mud_episodes.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(episodes, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], snake_ddqn::episodeCsvHeader());
  EXPECT_EQ(lines[1].rfind("mud,heuristic,1,0,1,0,12,80.5,", 0), 0u) << lines[1];

  std::ifstream summary_file(dir / "mud_summary.csv");
  std::string header;
  std::string row;
  std::getline(summary_file, header);
  std::getline(summary_file, row);
  EXPECT_EQ(header, snake_ddqn::summaryCsvHeader());
  EXPECT_EQ(row.rfind("mud,heuristic,2,1,0,0.5,-109.75,56,12,", 0), 0u) << row;
  EXPECT_FALSE(std::filesystem::exists(dir / "mud_summary.csv.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(EvaluationCsv, AnUnwritableOutputDirectoryIsFoundBeforeTheEpisodes)
{
  const auto dir = std::filesystem::temp_directory_path() / ("snake_ddqn_test_eval_probe_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  EXPECT_NO_THROW(snake_ddqn::checkEvaluationOutputDir((dir / "a" / "b").string()));
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a" / "b"));
  EXPECT_TRUE(std::filesystem::is_empty(dir / "a" / "b")) << "the probe is removed";
  std::string message;
  try
  {
    snake_ddqn::checkEvaluationOutputDir("/proc/self/eval");  // nothing can be created there, even by root
  }
  catch (const std::runtime_error& e)
  {
    message = e.what();
  }
  EXPECT_NE(message.find("/proc/self/eval: cannot create the output directory"), std::string::npos) << message;
  std::filesystem::remove_all(dir);
}

// evaluate_all.launch starts five evaluate_nodes on one output directory at the same moment: their start-up
// probes must not collide (one shared probe name once made a node fail with "cannot rename ... .tmp").
TEST(EvaluationCsv, ConcurrentProbesOfOneDirectoryDoNotCollide)
{
  const auto dir =
      std::filesystem::temp_directory_path() / ("snake_ddqn_test_eval_probes_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::atomic<int> failures{ 0 };
  std::vector<std::thread> probes;
  for (int k = 0; k < 8; ++k)
    probes.emplace_back([&] {
      for (int i = 0; i < 200; ++i)
      {
        try
        {
          snake_ddqn::checkEvaluationOutputDir(dir.string());
        }
        catch (const std::exception&)
        {
          ++failures;
        }
      }
    });
  for (auto& t : probes)
    t.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "every probe is removed";
  std::filesystem::remove_all(dir);
}
