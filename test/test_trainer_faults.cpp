// The Trainer under faults: physics blow-ups end and count episodes, a NaN/Inf loss stops learning and keeps
// the last good checkpoint, a run directory is never overwritten (resume or refuse), an unwritable directory
// or a full disk fails at start-up, CSV rows after the checkpoint are dropped on resume.
#include <sys/resource.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <limits>

#include "agent_test_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/common/csv_log.h"
#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/agent/greedy_policy.h"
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
using test::contains;

template <typename E, typename F>
std::string errorOf(F f)
{
  try
  {
    f();
  }
  catch (const E& e)
  {
    return e.what();
  }
  return "";
}

/// Column `column` of every data row of a CSV file.
std::vector<std::string> column(const std::string& path, int column)
{
  std::vector<std::string> out;
  const auto rows = test::fileLines(path);
  for (std::size_t i = 1; i < rows.size(); ++i)
  {
    std::istringstream row(rows[i]);
    std::string cell;
    for (int c = 0; c <= column; ++c)
      std::getline(row, cell, ',');
    out.push_back(cell);
  }
  return out;
}

/// The tiny task whose simulation "blows up" at the 3rd step of every episode whose number (1-based) is a
/// multiple of `every`; or gives `reward` at that step instead (a NaN, an absurd value).
class FaultyEnvironment : public TinyEnvironment
{
public:
  explicit FaultyEnvironment(int every, double reward = 0.0, bool fail = true)
    : every_(every), reward_(reward), fail_(fail)
  {
  }
  Observation reset(std::uint64_t seed) override
  {
    step_in_episode_ = 0;
    ++episode_;
    return TinyEnvironment::reset(seed);
  }
  StepResult step(int action) override
  {
    StepResult r = TinyEnvironment::step(action);
    if (++step_in_episode_ == 3 && episode_ % every_ == 0 && episode_ >= first_)
    {
      if (fail_)
        r.failed = true;
      else
        r.reward = reward_;
    }
    return r;
  }
  int first_ = 0;  ///< no fault before this episode

private:
  int every_;
  double reward_;
  bool fail_;
  int episode_ = 0;
  int step_in_episode_ = 0;
};

/// The tiny task with its goal removed, so that every episode has exactly max_episode_steps steps.
class EndlessEnvironment : public TinyEnvironment
{
public:
  StepResult step(int action) override
  {
    StepResult r = TinyEnvironment::step(action);
    r.terminated = false;
    r.reward = -1.0;
    return r;
  }
};

TEST(TrainerFaults, PhysicsBlowUpsEndTheEpisodeTrainingGoesOnAndTheyAreCounted)
{
  TempDir dir("faults_blowup");
  FaultyEnvironment env(3);  // episodes 3, 6, 9, 12 blow up at their 3rd step
  EndlessEnvironment steady;
  TrainingConfig training = test::smallTraining(dir.path(), 12);
  training.checkpoint_every = 1;
  Trainer trainer(test::smallAgent(), training, env);
  std::vector<EpisodeRecord> episodes;
  trainer.setEpisodeCallback([&](const EpisodeRecord& r) { episodes.push_back(r); });
  trainer.run();
  ASSERT_EQ(episodes.size(), 12u);
  int failed = 0;
  long long stored = 0;
  for (const auto& e : episodes)
  {
    const bool blows_up = e.episode % 3 == 0 && e.steps >= 3;
    EXPECT_EQ(e.failed, blows_up) << "episode " << e.episode;
    if (e.failed)
    {
      ++failed;
      EXPECT_EQ(e.steps, 3);  // ended at the blow-up
      EXPECT_FALSE(e.reached_goal || e.truncated);
    }
    stored += e.steps - (e.failed ? 1 : 0);  // the blown-up transition is not learned from
    EXPECT_EQ(e.failed_episodes, failed);
  }
  EXPECT_GE(failed, 2);
  EXPECT_EQ(trainer.failedEpisodes(), failed);
  EXPECT_EQ(trainer.episode(), 12);  // training went on
  const CheckpointInfo latest = readCheckpointInfo(dir.file("latest.pt"));
  EXPECT_EQ(latest.failed_episodes, failed);
  EXPECT_EQ(latest.replay_size, std::min<long long>(stored, 2000));
  // The run's log: the failed column of episodes.csv.
  const auto failed_column = column(dir.file("episodes.csv"), 7);
  ASSERT_EQ(failed_column.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_EQ(failed_column[i], episodes[i].failed ? "1" : "0");

  // The count survives a resume.
  TempDir dir2("faults_blowup_resumed");
  TrainingConfig more = test::smallTraining(dir2.path(), 13);
  Trainer resumed(test::smallAgent(), more, steady);
  resumed.resume(dir.file("latest.pt"));
  EXPECT_EQ(resumed.failedEpisodes(), failed);
}

TEST(TrainerFaults, NonFiniteRewardsAreFailuresNotLearnedFrom)
{
  TempDir dir("faults_nan_reward");
  FaultyEnvironment env(2, std::numeric_limits<double>::quiet_NaN(), /*fail=*/false);
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.path(), 8), env);
  std::vector<EpisodeRecord> episodes;
  trainer.setEpisodeCallback([&](const EpisodeRecord& r) { episodes.push_back(r); });
  trainer.run();
  ASSERT_EQ(episodes.size(), 8u);
  EXPECT_GE(trainer.failedEpisodes(), 2);
  for (const auto& e : episodes)
    EXPECT_EQ(std::isfinite(e.mean_loss) || std::isnan(e.mean_loss), true);
  // Nothing non-finite reached the network: every checkpoint loads.
  EXPECT_NO_THROW(GreedyPolicy::load(dir.file("latest.pt")));
}

TEST(TrainerFaults, SnakeTaskBlowingUpOnAWildTerrain)
{
  // A medium that pushes instead of dragging (negative damping, which the YAML reader refuses) makes the
  // physics explode within a few actions: the episode ends as failed, the run completes its episodes.
  const std::string config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/";
  GaitConfig gaits = loadGaitConfig(config_dir + "gaits.yaml");
  TerrainConfig wild = TerrainLibrary::load(config_dir + "terrains.yaml").get("default");
  wild.linear_damping = -20.0;
  wild.angular_damping = -20.0;
  SnakeTask task(loadTaskConfig(config_dir + "task.yaml"), loadSnakeConfig(config_dir + "snake.yaml"), gaits, wild);
  TempDir dir("faults_snake");
  AgentConfig agent = test::smallAgent();
  agent.min_replay_size = 4;
  agent.batch_size = 4;
  TrainingConfig training = test::smallTraining(dir.path(), 3);
  training.max_episode_steps = 20;
  Trainer trainer(agent, training, task);
  int failed = 0;
  trainer.setEpisodeCallback([&](const EpisodeRecord& r) { failed += r.failed; });
  EXPECT_EQ(trainer.run(), StopReason::EPISODES);
  EXPECT_EQ(trainer.episode(), 3);
  EXPECT_EQ(failed, 3);
  EXPECT_EQ(trainer.failedEpisodes(), 3);
  EXPECT_NO_THROW(GreedyPolicy::load(dir.file("latest.pt")));
}

TEST(TrainerFaults, AnInfiniteLossStopsLearningAndKeepsTheLastGoodCheckpoint)
{
  TempDir dir("faults_diverge");
  // From episode 6 on, the 3rd step of every episode gives an absurd (finite) reward: its squared TD error
  // overflows to an infinite loss as soon as the transition is drawn.
  FaultyEnvironment env(1, 3e38, /*fail=*/false);
  env.first_ = 6;
  TrainingConfig training = test::smallTraining(dir.path(), 100);
  training.checkpoint_every = 1;
  Trainer trainer(test::smallAgent(), training, env);
  std::string latest_bytes, best_bytes;
  int last_episode = 0;
  trainer.setEpisodeCallback([&](const EpisodeRecord& r) {
    latest_bytes = test::readFile(dir.file("latest.pt"));
    best_bytes = test::readFile(dir.file("best.pt"));
    last_episode = r.episode;
  });
  const std::string e = errorOf<TrainingDivergedError>([&] { trainer.run(); });
  ASSERT_NE(e, "") << "no divergence after " << trainer.episode() << " episodes";
  EXPECT_TRUE(contains(e, "the TD loss is infinite")) << e;
  EXPECT_TRUE(contains(e, "latest.pt (episode " + std::to_string(last_episode) + ")")) << e;
  EXPECT_TRUE(contains(e, "are kept as they were")) << e;
  EXPECT_GE(last_episode, 5);
  // The checkpoints on disk are the last good ones, byte for byte, and load.
  EXPECT_TRUE(test::readFile(dir.file("latest.pt")) == latest_bytes);
  EXPECT_TRUE(test::readFile(dir.file("best.pt")) == best_bytes);
  EXPECT_EQ(readCheckpointInfo(dir.file("latest.pt")).episode, last_episode);
  EXPECT_NO_THROW(GreedyPolicy::load(dir.file("best.pt")));
  // The log holds the good episodes only; the trainer refuses to go on.
  EXPECT_EQ(test::fileLines(dir.file("episodes.csv")).size(), static_cast<std::size_t>(last_episode) + 1);
  EXPECT_NE(errorOf<TrainingDivergedError>([&] { trainer.run(); }), "");
  // Its memory holds the absurd transition: a checkpoint of it would diverge again on resume.
  EXPECT_NE(errorOf<TrainingDivergedError>([&] { trainer.saveCheckpoint(dir.file("x.pt")); }), "");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.pt")));
}

TEST(TrainerFaults, TheAgentTakesNoStepOnANonFiniteLossAndSpotsNonFiniteWeights)
{
  torch::manual_seed(1);
  DdqnAgent agent(test::smallAgent(), 3);
  std::vector<Transition> batch(4);
  for (std::size_t i = 0; i < batch.size(); ++i)
  {
    batch[i].state = Observation(static_cast<int>(10 * i));
    batch[i].next_state = Observation(static_cast<int>(10 * i + 1));
    batch[i].action = static_cast<std::int8_t>(i % 3);
    batch[i].reward = 3e38f;
  }
  std::vector<torch::Tensor> before;
  for (const auto& p : agent.online().parameters())
    before.push_back(p.detach().clone());
  EXPECT_TRUE(std::isinf(agent.trainOn(batch)));
  std::size_t i = 0;
  for (const auto& p : agent.online().parameters())
    EXPECT_TRUE(torch::equal(p, before[i++])) << "a weight changed";
  EXPECT_TRUE(agent.finite());
  batch[0].reward = -1.0f;
  for (auto& t : batch)
    t.reward = -1.0f;
  EXPECT_TRUE(std::isfinite(agent.trainOn(batch)));
  EXPECT_TRUE(agent.finite());
  {
    torch::NoGradGuard no_grad;
    agent.target().parameters()[2].view(-1)[7] = std::numeric_limits<float>::infinity();
  }
  EXPECT_FALSE(agent.finite());
}

TEST(TrainerFaults, AnExistingRunIsRefusedUnlessResumed)
{
  TempDir dir("faults_existing");
  TinyEnvironment env;
  {
    Trainer first(test::smallAgent(), test::smallTraining(dir.path(), 3), env);
    first.run();
  }
  const std::string latest = test::readFile(dir.file("latest.pt"));
  const std::string episodes = test::readFile(dir.file("episodes.csv"));
  Trainer second(test::smallAgent(), test::smallTraining(dir.path(), 6), env);
  std::string e = errorOf<ConfigError>([&] { second.run(); });
  EXPECT_TRUE(contains(e, "'" + dir.path() + "' already holds a run (latest.pt, best.pt, episodes.csv, steps.csv)"))
      << e;
  EXPECT_TRUE(contains(e, "resume")) << e;
  EXPECT_TRUE(test::readFile(dir.file("latest.pt")) == latest);
  EXPECT_TRUE(test::readFile(dir.file("episodes.csv")) == episodes);
  EXPECT_EQ(second.episode(), 0);

  // Resumed, the same directory continues: rows 1..6 in order, the first three untouched.
  Trainer third(test::smallAgent(), test::smallTraining(dir.path(), 6), env);
  third.resume(dir.file("latest.pt"));
  third.run();
  EXPECT_EQ(column(dir.file("episodes.csv"), 0), (std::vector<std::string>{ "1", "2", "3", "4", "5", "6" }));
  EXPECT_EQ(test::readFile(dir.file("episodes.csv")).substr(0, episodes.size()), episodes);
  EXPECT_THROW(third.resume(dir.file("latest.pt")), std::logic_error);  // too late: the directory is open
}

TEST(TrainerFaults, OneTrainerPerDirectory)
{
  TempDir dir("faults_lock");
  TinyEnvironment env;
  auto first = std::make_unique<Trainer>(test::smallAgent(), test::smallTraining(dir.path(), 2), env);
  first->openOutputDir();
  Trainer second(test::smallAgent(), test::smallTraining(dir.path(), 2), env);
  const std::string e = errorOf<ConfigError>([&] { second.openOutputDir(); });
  EXPECT_TRUE(contains(e, "no other training process uses")) << e;
  first->run();
  first.reset();  // releases the lock
  second.resume(dir.file("latest.pt"));
  EXPECT_NO_THROW(second.openOutputDir());
}

TEST(TrainerFaults, AnUnwritableDirectoryOrAFullDiskFailsAtStartUp)
{
  TinyEnvironment env;
  // A directory where nothing can be created, even by root.
  Trainer proc(test::smallAgent(), test::smallTraining("/proc/self"), env);
  std::string e = errorOf<ConfigError>([&] { proc.openOutputDir(); });
  EXPECT_TRUE(contains(e, "key 'output_dir'") && contains(e, "a writable directory")) << e;
  if (::geteuid() != 0)
  {
    TempDir ro("faults_readonly");
    std::filesystem::permissions(ro.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    Trainer trainer(test::smallAgent(), test::smallTraining(ro.path() + "/run"), env);
    EXPECT_NE(errorOf<ConfigError>([&] { trainer.openOutputDir(); }), "");
    std::filesystem::permissions(ro.path(), std::filesystem::perms::owner_all);
  }

  // A full disk, as the process sees it: no file may grow beyond 64 kB (RLIMIT_FSIZE; writes then fail with
  // EFBIG instead of ENOSPC). The probe checkpoint fails at start-up, before any episode.
  TempDir full("faults_full");
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  Trainer trainer(test::smallAgent(), test::smallTraining(full.path(), 5), env);
  int episodes = 0;
  trainer.setEpisodeCallback([&](const EpisodeRecord&) { ++episodes; });
  e = errorOf<ConfigError>([&] { trainer.run(); });
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
  EXPECT_TRUE(contains(e, "room for checkpoints: the probe write failed")) << e;
  EXPECT_TRUE(contains(e, "File too large")) << e;
  EXPECT_EQ(episodes, 0);
  EXPECT_FALSE(std::filesystem::exists(full.file("latest.pt")));

  // The disk filling up later: the checkpoint write fails with a clear error, the previous one is intact.
  Trainer later(test::smallAgent(), test::smallTraining(full.path() + "/later", 6), env);
  later.setEpisodeCallback([&](const EpisodeRecord& r) {
    if (r.episode == 5)  // latest.pt of episode 5 written; from now on nothing fits
    {
      ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    }
  });
  std::string later_error;
  try
  {
    later.run();
  }
  catch (const std::exception& ex)
  {
    later_error = ex.what();
  }
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old_limit), 0);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(contains(later_error, "File too large")) << later_error;
  EXPECT_EQ(readCheckpointInfo(full.file("later/latest.pt")).episode, 5);
}

TEST(TrainerFaults, CsvWriteErrorsAreNotSilent)
{
  CsvLog log("/dev/full", { "a", "b" });  // every write: ENOSPC
  log.row({ 1.0, 2.0 });
  const std::string e = errorOf<std::runtime_error>([&] { log.flush(); });
  EXPECT_TRUE(contains(e, "/dev/full: writing failed: No space left on device")) << e;
}

TEST(TrainerFaults, ResumeDropsTheRowsAfterTheCheckpointAndRepeatsTheSameEpisodes)
{
  // An uninterrupted run of 8 episodes, latest.pt every 3 episodes. A kill after episode 7 is simulated:
  // latest.pt of episode 6, CSV rows up to episode 7 plus half a row, and a checkpoint temporary.
  TempDir dir("faults_trim"), reference("faults_trim_ref");
  TinyEnvironment env, env_ref;
  TrainingConfig training = test::smallTraining(dir.path(), 8);
  training.checkpoint_every = 3;
  std::string latest6;
  std::string episodes7, steps7;
  {
    Trainer full(test::smallAgent(), training, env);
    full.setEpisodeCallback([&](const EpisodeRecord& r) {
      if (r.episode == 6)
        latest6 = test::readFile(dir.file("latest.pt"));
      if (r.episode == 7)
      {
        episodes7 = test::readFile(dir.file("episodes.csv"));
        steps7 = test::readFile(dir.file("steps.csv"));
      }
    });
    full.run();
  }
  TrainingConfig ref_training = training;
  ref_training.output_dir = reference.path();
  {
    Trainer ref(test::smallAgent(), ref_training, env_ref);
    ref.run();
  }
  test::writeFile(dir.file("latest.pt"), latest6);
  test::writeFile(dir.file("episodes.csv"), episodes7 + "8,1");
  test::writeFile(dir.file("steps.csv"), steps7 + "17");
  test::writeFile(dir.file(".latest.pt.tmp-4242"), "half a checkpoint");

  const CheckpointInfo info = readCheckpointInfo(dir.file("latest.pt"));
  ASSERT_EQ(info.episode, 6);
  TinyEnvironment env2;
  Trainer resumed(test::smallAgent(), training, env2);
  resumed.resume(dir.file("latest.pt"));
  const OutputDirReport report = resumed.openOutputDir();
  EXPECT_EQ(report.episode_rows_dropped, 2);  // episode 7 and the half row
  EXPECT_EQ(report.removed_temporaries, (std::vector<std::string>{ ".latest.pt.tmp-4242" }));
  EXPECT_FALSE(std::filesystem::exists(dir.file(".latest.pt.tmp-4242")));
  const auto episode_rows = test::fileLines(dir.file("episodes.csv"));
  ASSERT_EQ(episode_rows.size(), 7u);  // header + 6
  EXPECT_EQ(episodes7.substr(0, test::readFile(dir.file("episodes.csv")).size()), test::readFile(dir.file("episodes.csv")))
      << "the kept rows are the rows written before, byte for byte";
  const auto step_numbers = column(dir.file("steps.csv"), 0);
  ASSERT_EQ(static_cast<long long>(step_numbers.size()), info.total_steps);
  EXPECT_EQ(step_numbers.back(), std::to_string(info.total_steps));
  // The steps of episode 7 and the half row.
  const long long step_rows7 = static_cast<long long>(std::count(steps7.begin(), steps7.end(), '\n')) - 1;
  EXPECT_EQ(report.step_rows_dropped, step_rows7 - info.total_steps + 1);

  // Resumed to the end, the logs equal the uninterrupted run's (but for the wall times, column 10).
  resumed.run();
  for (int c = 0; c < 12; ++c)
  {
    if (c != 10)
    {
      EXPECT_EQ(column(dir.file("episodes.csv"), c), column(reference.file("episodes.csv"), c)) << "column " << c;
    }
  }
  EXPECT_EQ(test::readFile(dir.file("steps.csv")), test::readFile(reference.file("steps.csv")));
}

}  // namespace
}  // namespace snake_ddqn
