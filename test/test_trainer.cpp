// The Trainer: episodes, records, CSV logs, best/latest checkpoints, target sync every N episodes, stop
// conditions, exact reproducibility from one seed, learning the tiny environment, a short SnakeTask run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "agent_test_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/rl/epsilon_schedule.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/snake_task.h"
#include "snake_ddqn/sim/terrain.h"
#include "snake_ddqn/agent/trainer.h"
#include "tiny_environment.h"

namespace snake_ddqn
{
namespace
{
using test::TempDir;
using test::TinyEnvironment;
using test::Recorded;
using test::fileLines;
using test::record;
using test::sameDouble;

// The parameters of one network ("online" or "target") stored in a checkpoint.
std::vector<torch::Tensor> storedNet(const std::string& path, const std::string& which)
{
  torch::serialize::InputArchive archive, net;
  readCheckpointFile(path, archive);
  archive.read(which, net);
  std::vector<torch::Tensor> out;
  for (const char* name : { "conv.weight", "conv.bias", "fc1.weight", "fc1.bias", "fc2.weight", "fc2.bias" })
  {
    torch::Tensor t;
    net.read(name, t);
    out.push_back(t);
  }
  return out;
}

bool equalNets(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b)
{
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!torch::equal(a[i], b[i]))
      return false;
  return true;
}

TEST(Trainer, WritesCheckpointsAndLogs)
{
  TempDir dir("trainer_files");
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.path(), 10), env);
  const Recorded run = record(trainer);
  ASSERT_EQ(run.episodes.size(), 10u);
  EXPECT_EQ(trainer.episode(), 10);
  EXPECT_EQ(trainer.totalSteps(), static_cast<long long>(run.steps.size()));

  for (const char* name : { "best.pt", "latest.pt", "episodes.csv", "steps.csv" })
    EXPECT_TRUE(std::filesystem::exists(dir.file(name))) << name;
  const auto episodes = fileLines(dir.file("episodes.csv"));
  ASSERT_EQ(episodes.size(), 11u);
  EXPECT_EQ(episodes[0],
            "episode,total_steps,epsilon,reward,steps,reached_goal,truncated,failed,mean_loss,mean_max_q,wall_time,sim_time,"
            "terrain_friction,terrain_anisotropy_along,terrain_anisotropy_side,terrain_rolling_friction,"
            "terrain_spinning_friction,terrain_restitution,terrain_linear_damping,terrain_angular_damping,"
            "terrain_contact_stiffness,terrain_contact_damping");
  const auto steps = fileLines(dir.file("steps.csv"));
  ASSERT_EQ(steps.size(), run.steps.size() + 1);
  EXPECT_EQ(steps[0], "step,episode,action,reward,epsilon,loss,max_q");
  EXPECT_EQ(steps[1].substr(0, 4), "1,1,");

  const CheckpointInfo latest = readCheckpointInfo(dir.file("latest.pt"));
  EXPECT_EQ(latest.episode, 10);
  EXPECT_EQ(latest.total_steps, trainer.totalSteps());
  EXPECT_EQ(latest.shape, networkShapeOf(NetworkConfig(), 3));
  EXPECT_DOUBLE_EQ(latest.epsilon, trainer.epsilon());
  EXPECT_EQ(latest.replay_size, std::min<int>(2000, static_cast<int>(trainer.totalSteps())));
  EXPECT_NE(latest.config_yaml.find("batch_size: 32"), std::string::npos);

  // best.pt: written at the episode with the highest reward, and only then.
  double best = -1e300;
  int best_episode = 0;
  for (const auto& e : run.episodes)
  {
    EXPECT_EQ(e.new_best, e.reward > best) << "episode " << e.episode;
    if (e.reward > best)
    {
      best = e.reward;
      best_episode = e.episode;
    }
  }
  EXPECT_DOUBLE_EQ(trainer.bestReward(), best);
  const CheckpointInfo best_info = readCheckpointInfo(dir.file("best.pt"));
  EXPECT_EQ(best_info.episode, best_episode);
  EXPECT_DOUBLE_EQ(best_info.best_reward, best);
  EXPECT_DOUBLE_EQ(best_info.last_episode_reward, best);

  // No temporary files are left behind by the atomic writes.
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(Trainer, RecordsFollowTheAlgorithm)
{
  TempDir dir("trainer_records");
  TinyEnvironment env;
  const AgentConfig agent = test::smallAgent();
  Trainer trainer(agent, test::smallTraining(dir.path(), 12), env);
  const Recorded run = record(trainer);
  const EpsilonSchedule schedule(agent.epsilon_initial, agent.epsilon_final, agent.epsilon_decay_steps);
  long long step = 0;
  for (const auto& s : run.steps)
  {
    ++step;
    EXPECT_EQ(s.step, step);
    EXPECT_DOUBLE_EQ(s.epsilon, schedule.value(step - 1));  // updated every step
    // One gradient step per environment step once the memory holds min_replay_size transitions.
    EXPECT_EQ(std::isnan(s.loss), step < agent.min_replay_size) << "step " << step;
  }
  EXPECT_EQ(trainer.gradientSteps(), trainer.totalSteps() - (agent.min_replay_size - 1));
  long long total = 0;
  for (const auto& e : run.episodes)
  {
    total += e.steps;
    EXPECT_EQ(e.total_steps, total);
    EXPECT_FALSE(e.failed);
    EXPECT_FALSE(e.interrupted);
    if (e.reached_goal)
    {
      EXPECT_FALSE(e.truncated);
      EXPECT_LE(e.steps, 20);
    }
    else
    {
      EXPECT_TRUE(e.truncated);
      EXPECT_EQ(e.steps, 20);  // Table I's step limit (here 20)
    }
    EXPECT_EQ(e.target_synced, e.episode % 5 == 0);
    EXPECT_DOUBLE_EQ(e.epsilon, schedule.value(e.total_steps));
  }
  // Episode rewards are the sums of their steps' rewards.
  std::size_t k = 0;
  for (const auto& e : run.episodes)
  {
    double sum = 0.0;
    for (int i = 0; i < e.steps; ++i)
      sum += run.steps[k++].reward;
    EXPECT_NEAR(e.reward, sum, 1e-9);
  }
}

TEST(Trainer, TargetNetCopiedEvery25Episodes)
{
  TempDir dir("trainer_sync");
  TinyEnvironment env;
  AgentConfig agent = test::smallAgent();
  agent.target_update_episodes = 25;  // the paper's value
  TrainingConfig training = test::smallTraining(dir.path(), 52);
  training.max_episode_steps = 4;
  training.checkpoint_every = 1000;
  Trainer trainer(agent, training, env);
  std::vector<int> synced;
  trainer.setEpisodeCallback([&](const EpisodeRecord& r) {
    if (r.target_synced)
      synced.push_back(r.episode);
    if (r.episode >= 23 && r.episode <= 26)
      trainer.saveCheckpoint(dir.file("ep" + std::to_string(r.episode) + ".pt"));
  });
  trainer.run();
  EXPECT_EQ(synced, (std::vector<int>{ 25, 50 }));
  const auto target23 = storedNet(dir.file("ep23.pt"), "target");
  const auto target24 = storedNet(dir.file("ep24.pt"), "target");
  const auto target25 = storedNet(dir.file("ep25.pt"), "target");
  const auto target26 = storedNet(dir.file("ep26.pt"), "target");
  EXPECT_TRUE(equalNets(target23, target24));   // frozen between syncs
  EXPECT_FALSE(equalNets(target24, target25));  // copied after episode 25
  EXPECT_TRUE(equalNets(target25, storedNet(dir.file("ep25.pt"), "online")));
  EXPECT_TRUE(equalNets(target25, target26));
  EXPECT_FALSE(equalNets(storedNet(dir.file("ep26.pt"), "online"), target26));
}

TEST(Trainer, SameSeedReproducesTheRunExactly)
{
  TempDir dir_a("trainer_seed_a"), dir_b("trainer_seed_b"), dir_c("trainer_seed_c");
  TinyEnvironment env_a, env_b, env_c;
  Trainer a(test::smallAgent(), test::smallTraining(dir_a.path(), 8), env_a);
  Trainer b(test::smallAgent(), test::smallTraining(dir_b.path(), 8), env_b);
  TrainingConfig other = test::smallTraining(dir_c.path(), 8);
  other.seed = 4;
  Trainer c(test::smallAgent(), other, env_c);
  const Recorded ra = record(a);
  const Recorded rb = record(b);
  const Recorded rc = record(c);
  ASSERT_EQ(ra.steps.size(), rb.steps.size());
  for (std::size_t i = 0; i < ra.steps.size(); ++i)
  {
    ASSERT_EQ(ra.steps[i].action, rb.steps[i].action) << "step " << i;
    ASSERT_EQ(ra.steps[i].reward, rb.steps[i].reward) << "step " << i;
    ASSERT_TRUE(sameDouble(ra.steps[i].loss, rb.steps[i].loss)) << "step " << i;
    ASSERT_EQ(ra.steps[i].max_q, rb.steps[i].max_q) << "step " << i;
  }
  for (int bin = 0; bin < kStateBins; ++bin)
    EXPECT_EQ(a.greedyAction(Observation(bin)), b.greedyAction(Observation(bin)));
  // Another seed gives another run (episode starts, exploration, initial weights).
  bool differs = ra.steps.size() != rc.steps.size();
  for (std::size_t i = 0; !differs && i < ra.steps.size(); ++i)
    differs = ra.steps[i].action != rc.steps[i].action || ra.steps[i].max_q != rc.steps[i].max_q;
  EXPECT_TRUE(differs);
}

TEST(Trainer, StopConditions)
{
  {
    TempDir dir("trainer_steps");
    TinyEnvironment env;
    TrainingConfig training = test::smallTraining(dir.path(), 1000);
    training.max_total_steps = 95;
    Trainer trainer(test::smallAgent(), training, env);
    const Recorded run = record(trainer);
    EXPECT_EQ(trainer.totalSteps(), 95);
    EXPECT_TRUE(run.episodes.back().truncated || run.episodes.back().reached_goal);
    EXPECT_EQ(readCheckpointInfo(dir.file("latest.pt")).total_steps, 95);
  }
  {
    TempDir dir("trainer_stop");
    TinyEnvironment env;
    Trainer trainer(test::smallAgent(), test::smallTraining(dir.path(), 1000), env);
    Recorded run;
    trainer.setEpisodeCallback([&run](const EpisodeRecord& r) { run.episodes.push_back(r); });
    trainer.setStepCallback([&run](const StepRecord& r) { run.steps.push_back(r); });
    const StopReason reason = trainer.run([&] { return run.steps.size() >= 31; });
    EXPECT_EQ(reason, StopReason::REQUESTED);
    EXPECT_EQ(run.steps.size(), 31u);  // asked after every step
    EXPECT_TRUE(run.episodes.back().interrupted);
    EXPECT_EQ(readCheckpointInfo(dir.file("latest.pt")).total_steps, 31);
    // A cut-short episode is never the best.
    for (const auto& e : run.episodes)
      EXPECT_FALSE(e.interrupted && e.new_best);
  }
}

TEST(Trainer, RejectsMismatchedEnvironmentsAndOutputDirs)
{
  class WrongInput : public TinyEnvironment
  {
  public:
    // One row: the 2 x 2 kernel of Fig. 6 does not fit.
    std::shared_ptr<const ObservationEncoder> encoder() const override { return std::make_shared<BinRowsEncoder>(1); }
  };
  class NoEncoder : public TinyEnvironment
  {
  public:
    std::shared_ptr<const ObservationEncoder> encoder() const override { return nullptr; }
  };
  WrongInput wrong;
  NoEncoder none;
  TempDir dir("trainer_bad");
  EXPECT_THROW(Trainer(test::smallAgent(), test::smallTraining(dir.path()), wrong), ConfigError);
  EXPECT_THROW(Trainer(test::smallAgent(), test::smallTraining(dir.path()), none), ConfigError);
  AgentConfig bad = test::smallAgent();
  bad.gamma = 2.0;
  TinyEnvironment env;
  EXPECT_THROW(Trainer(bad, test::smallTraining(dir.path()), env), ConfigError);
  test::writeFile(dir.file("a_file"), "x");
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.file("a_file") + "/run"), env);
  EXPECT_THROW(trainer.run(), ConfigError);
}

TEST(Trainer, LearnsTheTinyEnvironmentsOptimalPolicy)
{
  // The paper's algorithm and hyper-parameters, with the schedule scaled to the tiny task: epsilon decays over
  // 2,000 steps, the target net is copied every 5 episodes. The greedy policy must be optimal in every
  // non-goal state (move towards the centre) within a bounded number of steps.
  TempDir dir("trainer_learn");
  TinyEnvironment env;
  AgentConfig agent;
  agent.min_replay_size = 200;
  agent.replay_capacity = 30000;
  agent.epsilon_decay_steps = 2000;
  agent.target_update_episodes = 5;
  agent.learning_rate = 0.001;
  TrainingConfig training = test::smallTraining(dir.path(), 100000);
  training.seed = std::getenv("SNAKE_DDQN_TEST_SEED") ? std::stoull(std::getenv("SNAKE_DDQN_TEST_SEED")) : 3;
  training.max_total_steps = 5000;
  training.checkpoint_every = 100000;
  training.step_log = false;
  Trainer trainer(agent, training, env);
  trainer.run();
  int wrong = 0;
  for (int bin = 0; bin < kStateBins; ++bin)
    if (!TinyEnvironment::isGoal(bin) && trainer.greedyAction(Observation(bin)) != TinyEnvironment::optimalAction(bin))
      ++wrong;
  EXPECT_EQ(wrong, 0) << "non-optimal greedy actions after " << trainer.totalSteps() << " steps";
  // The best checkpoint's greedy policy reaches the goal from every start.
  GreedyPolicy policy = GreedyPolicy::load(dir.file("latest.pt"));
  EvaluationConfig evaluation;
  evaluation.max_episode_steps = 100;
  Evaluator evaluator(env, policy, evaluation);
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    const EpisodeOutcome e = evaluator.runSeededEpisode(seed);
    EXPECT_TRUE(e.reached_goal) << "seed " << seed;
    EXPECT_LE(e.steps, 8);  // at most 60 / 8 moves from any start
  }
}

TEST(Trainer, ShortRunOnTheSnakeTask)
{
  const std::string config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/";
  SnakeTask task(loadTaskConfig(config_dir + "task.yaml"), loadSnakeConfig(config_dir + "snake.yaml"),
                 loadGaitConfig(config_dir + "gaits.yaml"),
                 TerrainLibrary::load(config_dir + "terrains.yaml").get("mud"));
  TempDir dir("trainer_snake");
  AgentConfig agent;
  agent.min_replay_size = 16;
  agent.batch_size = 16;
  agent.target_update_episodes = 2;
  TrainingConfig training;
  training.episodes = 3;
  training.max_episode_steps = 10;
  training.checkpoint_every = 2;
  training.output_dir = dir.path();
  Trainer trainer(agent, training, task);
  const Recorded run = record(trainer);
  ASSERT_EQ(run.episodes.size(), 3u);
  for (const char* name : { "best.pt", "latest.pt", "episodes.csv", "steps.csv" })
    EXPECT_TRUE(std::filesystem::exists(dir.file(name))) << name;
  EXPECT_EQ(fileLines(dir.file("episodes.csv")).size(), 4u);
  EXPECT_EQ(fileLines(dir.file("steps.csv")).size(), run.steps.size() + 1);
  for (const auto& e : run.episodes)
  {
    EXPECT_FALSE(e.failed);
    EXPECT_GT(e.sim_time, 0.0);  // the SnakeTask's simulated clock
    EXPECT_NEAR(e.sim_time, e.steps * loadGaitConfig(config_dir + "gaits.yaml").action_duration, 0.05);
  }
  for (const auto& s : run.steps)
    EXPECT_TRUE(s.reward == 100.0 || s.reward <= -1.0) << s.reward;
  const GreedyPolicy policy = GreedyPolicy::load(dir.file("best.pt"));
  EXPECT_EQ(policy.actionCount(), 3);
}

TEST(Trainer, EachEpisodesRandomisedTerrainIsLogged)
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.terrain = "default";
  sources.override_files = { sources.config_dir + "/randomised.yaml" };
  RunConfig run = loadRunConfig(sources);
  run.training.episodes = 4;
  run.training.max_episode_steps = 2;
  run.agent.min_replay_size = 4;
  run.agent.batch_size = 4;
  auto records = [&](const std::string& name) {
    TempDir dir(name);
    run.training.output_dir = dir.path();
    const std::unique_ptr<SnakeTask> task = makeTrainingTask(run);
    Trainer trainer(run.agent, run.training, *task);
    std::vector<EpisodeRecord> episodes = record(trainer).episodes;
    // episodes.csv holds what the records hold: 10 terrain columns after sim_time.
    const std::vector<std::string> lines = fileLines(dir.file("episodes.csv"));
    EXPECT_NE(lines.at(0).find("sim_time,terrain_friction,terrain_anisotropy_along"), std::string::npos);
    EXPECT_EQ(lines.size(), episodes.size() + 1);
    return episodes;
  };
  const std::vector<EpisodeRecord> episodes = records("trainer_randomised");
  ASSERT_EQ(episodes.size(), 4u);
  const std::vector<std::string>& names = terrainParameterNames();
  const std::vector<double> base = terrainParameterValues(run.terrain);
  for (const EpisodeRecord& e : episodes)
  {
    ASSERT_EQ(e.terrain_parameters.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
    {
      bool ranged = false;
      for (const TerrainRange& range : run.terrain_randomisation.ranges)
        if (range.parameter == names[i])
        {
          ranged = true;
          EXPECT_GE(e.terrain_parameters[i], range.min) << names[i];
          EXPECT_LE(e.terrain_parameters[i], range.max) << names[i];
        }
      if (!ranged)
      {
        EXPECT_EQ(e.terrain_parameters[i], base[i]) << names[i];
      }
    }
  }
  EXPECT_NE(episodes[0].terrain_parameters, episodes[1].terrain_parameters);
  // The same run again: the same terrains, episode by episode.
  const std::vector<EpisodeRecord> again = records("trainer_randomised_again");
  for (std::size_t i = 0; i < episodes.size(); ++i)
    EXPECT_EQ(again[i].terrain_parameters, episodes[i].terrain_parameters) << "episode " << i + 1;
}

}  // namespace
}  // namespace snake_ddqn
