// The Trainer: episodes, records, CSV logs, best/latest checkpoints, target sync every N episodes, stop
// conditions, exact reproducibility from one seed, learning the tiny environment, a short SnakeTask run,
// model selection by validation, demonstration episodes, warm starts.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "agent_test_util.h"
#include "config_test_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/rl/training/epsilon_schedule.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/task/snake_task.h"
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
            "collision_steps,terrain_friction,terrain_anisotropy_along,terrain_anisotropy_side,terrain_rolling_friction,"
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

TEST(Trainer, AWarmStartTakesAnotherRunsWeightsAndNothingElse)
{
  TempDir source_dir("trainer_warm_source"), dir("trainer_warm"), fresh_dir("trainer_warm_fresh");
  TinyEnvironment env;
  Trainer source(test::smallAgent(), test::smallTraining(source_dir.path(), 10), env);
  source.run();
  ASSERT_GT(source.gradientSteps(), 0);  // its weights are not the drawn ones
  const std::string weights = source_dir.file("latest.pt");

  TrainingConfig training = test::smallTraining(dir.path(), 3);  // the source's seed: only the file differs
  training.init_weights = weights;
  {
    Trainer warm(test::smallAgent(), training, env);
    warm.openOutputDir();
    EXPECT_EQ(warm.episode(), 0);
    EXPECT_EQ(warm.totalSteps(), 0);
    EXPECT_EQ(warm.gradientSteps(), 0);
    EXPECT_EQ(warm.epsilon(), test::smallAgent().epsilon_initial);
    warm.saveCheckpoint(dir.file("start.pt"));
    // Both nets are the source's online net; a run without the warm start begins from other weights.
    EXPECT_TRUE(equalNets(storedNet(dir.file("start.pt"), "online"), storedNet(weights, "online")));
    EXPECT_TRUE(equalNets(storedNet(dir.file("start.pt"), "target"), storedNet(weights, "online")));
    Trainer fresh(test::smallAgent(), test::smallTraining(fresh_dir.path(), 3), env);
    fresh.saveCheckpoint(fresh_dir.file("start.pt"));
    EXPECT_FALSE(equalNets(storedNet(fresh_dir.file("start.pt"), "online"), storedNet(weights, "online")));
    // An empty replay memory, and the file it started from in the checkpoint's config.
    const CheckpointInfo start = readCheckpointInfo(dir.file("start.pt"));
    EXPECT_EQ(start.replay_size, 0);
    AgentConfig recorded_agent;
    TrainingConfig recorded;
    ddqnConfigFromYaml(YAML::Load(start.config_yaml), "start.pt", recorded_agent, recorded);
    EXPECT_EQ(recorded.init_weights, weights);

    warm.run();
    EXPECT_EQ(warm.episode(), 3);
  }  // its lock on the run directory released
  // A resume reads its own checkpoint's weights, not the warm start's file (gone now).
  std::filesystem::remove_all(source_dir.path());
  training.episodes = 5;
  Trainer resumed(test::smallAgent(), training, env);
  resumed.resume(dir.file("latest.pt"));
  resumed.run();
  EXPECT_EQ(resumed.episode(), 5);
}

TEST(Trainer, AWarmStartThatDoesNotFitIsRefusedBeforeTheRunDirectoryIsMade)
{
  TempDir source_dir("trainer_warm_other"), dir("trainer_warm_refused");
  TinyEnvironment env;
  AgentConfig narrow = test::smallAgent();
  narrow.network.hidden_units = 32;
  Trainer source(narrow, test::smallTraining(source_dir.path(), 1), env);
  source.run();

  TrainingConfig training = test::smallTraining(dir.file("run"), 1);
  training.init_weights = source_dir.file("latest.pt");
  Trainer warm(test::smallAgent(), training, env);
  std::string error = test::checkpointErrorOf([&] { warm.openOutputDir(); });
  EXPECT_EQ(error.rfind(source_dir.file("latest.pt") + ": the checkpoint's network (", 0), 0u) << error;
  EXPECT_NE(error.find("fc 32"), std::string::npos) << error;
  EXPECT_NE(error.find("fc 64"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));

  training.init_weights = dir.file("missing.pt");
  Trainer missing(test::smallAgent(), training, env);
  error = test::checkpointErrorOf([&] { missing.run(); });
  EXPECT_NE(error.find(dir.file("missing.pt")), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));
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
    // episodes.csv holds what the records hold: 10 terrain columns after collision_steps.
    const std::vector<std::string> lines = fileLines(dir.file("episodes.csv"));
    EXPECT_NE(lines.at(0).find("collision_steps,terrain_friction,terrain_anisotropy_along"), std::string::npos);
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

TrainingConfig validatedTraining(const std::string& dir, int episodes)
{
  TrainingConfig t = test::smallTraining(dir, episodes);
  t.model_selection = ModelSelection::VALIDATION;
  t.validation_every = 4;
  t.validation_episodes = 5;
  t.validation_seed = 11;
  return t;
}

/// validation.csv without its wall_time column (the last one).
std::vector<std::string> validationRows(const std::string& path)
{
  std::vector<std::string> rows = fileLines(path);
  for (std::string& row : rows)
    row = row.substr(0, row.rfind(','));
  return rows;
}

TEST(Trainer, ModelSelectionByValidation)
{
  TempDir paper_dir("trainer_paper_selection"), dir("trainer_validation"), resumed_dir("trainer_validation_resumed");
  TinyEnvironment paper_env, env, validation_env;
  Trainer paper(test::smallAgent(), test::smallTraining(paper_dir.path(), 10), paper_env);
  Trainer validated(test::smallAgent(), validatedTraining(dir.path(), 10), env, &validation_env);
  std::vector<ValidationRecord> validations;
  validated.setValidationCallback([&](const ValidationRecord& v) { validations.push_back(v); });
  const Recorded paper_run = record(paper);
  const Recorded run = record(validated);

  // Training is untouched by its validations: the same steps, episodes and latest.pt weights.
  ASSERT_EQ(run.steps.size(), paper_run.steps.size());
  for (std::size_t i = 0; i < run.steps.size(); ++i)
  {
    ASSERT_EQ(run.steps[i].action, paper_run.steps[i].action) << "step " << i;
    ASSERT_EQ(run.steps[i].reward, paper_run.steps[i].reward) << "step " << i;
    ASSERT_TRUE(sameDouble(run.steps[i].loss, paper_run.steps[i].loss)) << "step " << i;
  }
  EXPECT_TRUE(equalNets(storedNet(dir.file("latest.pt"), "online"), storedNet(paper_dir.file("latest.pt"), "online")));
  EXPECT_FALSE(std::filesystem::exists(paper_dir.file("validation.csv")));

  // Every validation_every episodes and after the last: episodes 4, 8 and 10, each of 5 greedy episodes.
  ASSERT_EQ(validations.size(), 3u);
  const int expected_episodes[] = { 4, 8, 10 };
  double best = -1e300;
  int best_episode = 0;
  for (std::size_t i = 0; i < validations.size(); ++i)
  {
    const ValidationRecord& v = validations[i];
    EXPECT_EQ(v.episode, expected_episodes[i]);
    EXPECT_EQ(v.episodes, 5);
    EXPECT_EQ(v.total_steps, run.episodes[v.episode - 1].total_steps);
    EXPECT_EQ(v.new_best, v.mean_reward > best) << "validation after episode " << v.episode;
    if (v.new_best)
    {
      best = v.mean_reward;
      best_episode = v.episode;
    }
  }
  // An episode is new_best exactly when best.pt was written after it: after a validation that improved.
  for (const EpisodeRecord& e : run.episodes)
  {
    bool improved = false;
    for (const ValidationRecord& v : validations)
      improved = improved || (v.episode == e.episode && v.new_best);
    EXPECT_EQ(e.new_best, improved) << "episode " << e.episode;
  }
  EXPECT_DOUBLE_EQ(validated.bestValidationReward(), best);
  const CheckpointInfo best_info = readCheckpointInfo(dir.file("best.pt"));
  EXPECT_EQ(best_info.episode, best_episode);
  EXPECT_EQ(best_info.best_validation_episode, best_episode);
  EXPECT_DOUBLE_EQ(best_info.best_validation_reward, best);

  // best.pt's greedy policy, evaluated on the validation episodes, earns the mean reward it was chosen by.
  TinyEnvironment fresh;
  GreedyPolicy policy = GreedyPolicy::load(dir.file("best.pt"));
  EvaluationConfig episodes;
  episodes.episodes = 5;
  episodes.seed = 11;
  episodes.max_episode_steps = 20;
  Evaluator evaluator(fresh, policy, episodes);
  EXPECT_DOUBLE_EQ(summarize(evaluator.run()).mean_reward, best);

  const std::vector<std::string> rows = validationRows(dir.file("validation.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "episode,total_steps,episodes,successes,mean_reward,mean_steps,new_best");
  EXPECT_EQ(rows[1].substr(0, 2), "4,");

  // Resumed after episode 8 (a validation and a latest.pt), the run goes on as if never stopped.
  {
    TinyEnvironment first_env, first_validation;
    Trainer first(test::smallAgent(), validatedTraining(resumed_dir.path(), 8), first_env, &first_validation);
    record(first);
  }
  TinyEnvironment resumed_env, resumed_validation;
  Trainer resumed(test::smallAgent(), validatedTraining(resumed_dir.path(), 10), resumed_env, &resumed_validation);
  resumed.resume(resumed_dir.file("latest.pt"));
  EXPECT_DOUBLE_EQ(resumed.bestValidationReward(), std::max(validations[0].mean_reward, validations[1].mean_reward));
  record(resumed);
  EXPECT_EQ(validationRows(resumed_dir.file("validation.csv")), rows);
  EXPECT_DOUBLE_EQ(resumed.bestValidationReward(), best);
  EXPECT_EQ(readCheckpointInfo(resumed_dir.file("best.pt")).episode, best_episode);
}

/// The tiny environment that also records, before every step, the action the heuristic would take and the
/// action taken.
class RecordingTinyEnvironment : public TinyEnvironment
{
public:
  StepResult step(int action) override
  {
    heuristic_actions.push_back(heuristic_.selectAction(observe(), info()));
    taken_actions.push_back(action);
    return TinyEnvironment::step(action);
  }
  std::vector<int> heuristic_actions, taken_actions;

private:
  HeuristicPolicy heuristic_{ HeuristicPolicy::kDefaultThresholdDeg };
};

/// smallAgent with learning from the 16th transition on: the heuristic reaches the tiny goal in about 4 steps.
AgentConfig earlyLearningAgent()
{
  AgentConfig a = test::smallAgent();
  a.min_replay_size = 16;
  a.batch_size = 16;
  return a;
}

TrainingConfig demonstratedTraining(const std::string& dir, int episodes)
{
  TrainingConfig t = test::smallTraining(dir, episodes);
  t.demonstration_episodes = 7;
  t.demonstrator = "heuristic";
  return t;
}

TEST(Trainer, DemonstrationEpisodesAreActedByTheDemonstratorLearnedFromAndNeverBest)
{
  TempDir dir("trainer_demonstrations"), resumed_dir("trainer_demonstrations_resumed");
  RecordingTinyEnvironment env;
  Trainer trainer(earlyLearningAgent(), demonstratedTraining(dir.path(), 10), env);
  const Recorded run = record(trainer);
  ASSERT_EQ(run.episodes.size(), 10u);
  ASSERT_EQ(env.taken_actions.size(), run.steps.size());
  std::size_t demonstrated_steps = 0, own_steps_unlike_heuristic = 0;
  bool learned_in_demonstrations = false;
  for (std::size_t i = 0; i < run.steps.size(); ++i)
  {
    if (run.steps[i].episode <= 7)
    {
      ++demonstrated_steps;
      EXPECT_EQ(env.taken_actions[i], env.heuristic_actions[i]) << "step " << i + 1;
      learned_in_demonstrations = learned_in_demonstrations || !std::isnan(run.steps[i].loss);
    }
    else
      own_steps_unlike_heuristic += env.taken_actions[i] != env.heuristic_actions[i];
  }
  EXPECT_GT(demonstrated_steps, 16u);  // more than min_replay_size: gradient steps began during them
  EXPECT_TRUE(learned_in_demonstrations);
  EXPECT_GT(own_steps_unlike_heuristic, 0u);  // epsilon-greedy from episode 8 (epsilon still near 1)
  // best.pt: never a demonstrated episode; the first own one is the first candidate.
  for (const EpisodeRecord& e : run.episodes)
    EXPECT_TRUE(e.episode > 7 || !e.new_best) << "episode " << e.episode;
  EXPECT_TRUE(run.episodes[7].new_best);

  // Resumed inside the demonstrations (latest.pt of episode 5), the run goes on as if never stopped.
  {
    RecordingTinyEnvironment first_env;
    Trainer first(earlyLearningAgent(), demonstratedTraining(resumed_dir.path(), 5), first_env);
    record(first);
  }
  RecordingTinyEnvironment resumed_env;
  Trainer resumed(earlyLearningAgent(), demonstratedTraining(resumed_dir.path(), 10), resumed_env);
  resumed.resume(resumed_dir.file("latest.pt"));
  const Recorded rest = record(resumed);
  ASSERT_EQ(rest.episodes.size(), 5u);
  const std::size_t offset = run.steps.size() - rest.steps.size();
  for (std::size_t i = 0; i < rest.steps.size(); ++i)
  {
    ASSERT_EQ(rest.steps[i].action, run.steps[offset + i].action) << "step " << offset + i + 1;
    ASSERT_TRUE(sameDouble(rest.steps[i].loss, run.steps[offset + i].loss)) << "step " << offset + i + 1;
  }
  EXPECT_TRUE(equalNets(storedNet(resumed_dir.file("latest.pt"), "online"), storedNet(dir.file("latest.pt"), "online")));
}

/// The tiny task as a camera would sense it: the goal's bearing seen mirrored (3 (60 - bin) deg), so that the
/// heuristic told the bin and the one steering by the camera's goal turn opposite ways off the centre. Records the
/// latter's action before every step.
class MirroredCameraTinyEnvironment : public RecordingTinyEnvironment
{
public:
  GoalSensing goalSensing() const override { return GoalSensing::CAMERA; }
  EnvironmentInfo info() const override
  {
    EnvironmentInfo i;
    SensedGoal sensed;
    sensed.beta_deg = 3.0 * (kCentre - observe()[0]);
    sensed.actions_since_seen = 0;
    i.sensed_goal = sensed;
    return i;
  }
  StepResult step(int action) override
  {
    camera_heuristic_actions.push_back(camera_heuristic_->selectAction(observe(), info()));
    return RecordingTinyEnvironment::step(action);
  }
  std::vector<int> camera_heuristic_actions;

private:
  std::unique_ptr<Policy> camera_heuristic_ =
      makeBaselinePolicy("heuristic", 3, HeuristicPolicy::kDefaultThresholdDeg, GoalSensing::CAMERA);
};

// With camera sensing the demonstrations are the heuristic's with the camera's goal, not with the simulator's.
TEST(Trainer, DemonstratorSteersByTheCamerasGoalWithCameraSensing)
{
  TempDir dir("trainer_camera_demonstrations");
  MirroredCameraTinyEnvironment env;
  Trainer trainer(earlyLearningAgent(), demonstratedTraining(dir.path(), 8), env);
  const Recorded run = record(trainer);
  std::size_t demonstrated_steps = 0, unlike_told_heuristic = 0;
  for (std::size_t i = 0; i < run.steps.size(); ++i)
    if (run.steps[i].episode <= 7)
    {
      ++demonstrated_steps;
      EXPECT_EQ(env.taken_actions[i], env.camera_heuristic_actions[i]) << "step " << i + 1;
      unlike_told_heuristic += env.taken_actions[i] != env.heuristic_actions[i];
    }
  EXPECT_GT(demonstrated_steps, 0u);
  EXPECT_GT(unlike_told_heuristic, 0u);
}

TEST(Trainer, DemonstrationsNeedAKnownDemonstratorAndNoOverlappedPhysics)
{
  TrainingConfig t = demonstratedTraining("unused", 10);
  t.demonstrator = "oracle";
  test::expectContains(test::errorOf([&] { t.validate(); }),
                       "training: key 'demonstrator': value 'oracle' is invalid: expected one of heuristic, avoider");
  t.demonstrator = "avoider";
  t.overlap_physics = true;
  test::expectContains(test::errorOf([&] { t.validate(); }),
                       "training: key 'demonstration_episodes': value '7' is invalid: expected 0 with "
                       "overlap_physics true");
  t.demonstration_episodes = 0;
  EXPECT_NO_THROW(t.validate());
}

TEST(Trainer, ModelSelectionByValidationNeedsItsOwnEnvironment)
{
  TempDir dir("trainer_validation_env");
  TinyEnvironment env;
  const std::string missing = test::errorOf([&] { Trainer t(test::smallAgent(), validatedTraining(dir.path(), 4), env); });
  EXPECT_NE(missing.find("'model_selection'"), std::string::npos) << missing;
  EXPECT_NE(test::errorOf([&] { Trainer t(test::smallAgent(), validatedTraining(dir.path(), 4), env, &env); }), "");
  // With the paper's selection a validation environment is not used, and nothing is validated.
  TinyEnvironment unused;
  Trainer paper(test::smallAgent(), test::smallTraining(dir.path(), 4), env, &unused);
  record(paper);
  EXPECT_EQ(unused.resets_, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("validation.csv")));
}

}  // namespace
}  // namespace snake_ddqn
