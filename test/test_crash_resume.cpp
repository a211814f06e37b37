// kill -9 of a training process at random moments, many times in a row (snake_train: train_node's training
// without ROS, the same Trainer, SnakeTask and checkpoints): after every kill latest.pt and best.pt load,
// resuming continues from latest.pt with its counters and epsilon, no CSV row of a checkpointed episode is
// lost, and the run ends exactly like one that was never killed. SIGINT and SIGTERM stop cleanly. A warm start
// (--init-weights) from another run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>

#include "agent_test_util.h"
#include "process_util.h"
#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/agent/greedy_policy.h"

namespace snake_ddqn
{
namespace
{
using test::TempDir;

/// A tiny run: 50 ms actions (12 physics steps), 5-step episodes, a small network, a checkpoint every episode.
std::string tinyOverrides(int episodes)
{
  return "gaits: {action_duration: 0.05, transition_time: 0.02}\n"
         "agent:\n"
         "  network: {conv_channels: 4, hidden_units: 8}\n"
         "  min_replay_size: 8\n"
         "  batch_size: 8\n"
         "  replay_capacity: 300\n"
         "  epsilon_decay_steps: 300\n"
         "  target_update_episodes: 2\n"
         "training:\n"
         "  episodes: " + std::to_string(episodes) + "\n"
         "  max_episode_steps: 5\n"
         "  checkpoint_every: 1\n"
         "  rolling_window: 5\n"
         "  seed: 11\n";
}

/// Every column of a CSV text but `skip` (the wall times differ between runs).
std::string withoutColumn(const std::string& text, int skip)
{
  std::string out;
  for (const auto& line : test::splitLines(text))
  {
    std::istringstream row(line);
    std::string cell;
    int c = 0;
    while (std::getline(row, cell, ','))
      if (c++ != skip)
        out += cell + ",";
    out += "\n";
  }
  return out;
}

/// The text of the episodes.csv rows 1..n (header excluded), each with its newline.
std::string firstRows(const std::string& csv, int n)
{
  std::size_t pos = csv.find('\n') + 1;
  for (int i = 0; i < n && pos != 0; ++i)
    pos = csv.find('\n', pos) + 1;
  return csv.substr(0, pos);
}

class CrashResumeTest : public ::testing::Test
{
protected:
  CrashResumeTest() : dir_("crash_resume")
  {
    test::writeFile(dir_.file("endless.yaml"), tinyOverrides(1000000));
  }

  std::vector<std::string> command(const std::string& run, const std::string& overrides, bool resume) const
  {
    std::vector<std::string> args = { SNAKE_TRAIN_EXECUTABLE, "--output-dir", dir_.file(run), "--overrides",
                                      dir_.file(overrides), "--terrain", "default" };
    if (resume)
      args.push_back("--resume");
    return args;
  }

  /// Waits until `log` holds `text` (or the process ended); false after `timeout` [s].
  static bool waitForText(const std::string& log, const std::string& text, pid_t pid, double timeout)
  {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (std::chrono::steady_clock::now() < deadline)
    {
      if (test::readFile(log).find(text) != std::string::npos)
        return true;
      siginfo_t info{};
      if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid)
        return test::readFile(log).find(text) != std::string::npos;  // ended (not reaped: waitProcess does)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  TempDir dir_;
};

TEST_F(CrashResumeTest, TwentyTwoKillsInARowLoseNothing)
{
  const int kKills = 22;
  std::mt19937_64 rng(std::getenv("SNAKE_DDQN_TEST_SEED") ? std::stoull(std::getenv("SNAKE_DDQN_TEST_SEED")) : 1);
  const std::string latest = dir_.file("run/latest.pt");
  const std::string best = dir_.file("run/best.pt");
  const std::string episodes_csv = dir_.file("run/episodes.csv");
  CheckpointInfo before;  // latest.pt after the previous kill
  bool have_checkpoint = false;
  std::string kept_rows;  // episodes.csv rows of that checkpoint's episodes
  int kills_mid_checkpoint = 0;
  int kills_in_training = 0;  // after the process had finished an episode
  long long start_up_us = 1000000;  // measured by the first run [us]

  for (int kill = 0; kill < kKills; ++kill)
  {
    SCOPED_TRACE("kill " + std::to_string(kill + 1));
    const std::string log = dir_.file("kill_" + std::to_string(kill) + ".log");
    const auto started = std::chrono::steady_clock::now();
    const pid_t pid = test::startProcess(command("run", "endless.yaml", have_checkpoint), log);
    if (!have_checkpoint)
    {
      // The first kill once an episode is done (a run killed before its first checkpoint cannot be resumed);
      // the time that took is the start-up time of this machine (about 1 s; more under a sanitizer).
      ASSERT_TRUE(waitForText(log, "episode 1 ", pid, 60.0)) << test::readFile(log);
      start_up_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started)
                        .count();
    }
    // A random moment: a third of the kills during start-up (loading, resume, CSV trimming), the others during
    // the following second of training (episodes of about 35 ms: steps, the CSV flush, checkpoint writes).
    const bool in_start_up = std::uniform_int_distribution<int>(0, 2)(rng) == 0;
    std::this_thread::sleep_until(
        started + std::chrono::microseconds(
                      in_start_up ? std::uniform_int_distribution<long long>(0, start_up_us)(rng)
                                  : std::uniform_int_distribution<long long>(start_up_us, start_up_us + 1000000)(rng)));
    ::kill(pid, SIGKILL);
    const test::ProcessResult r = test::waitProcess(pid, 30.0);
    const std::string output = test::readFile(log);
    if (r.signal != SIGKILL)
    {
      ADD_FAILURE() << "the trainer ended before the kill (" << r.exit_code << "):\n" << output;
      break;
    }
    if (have_checkpoint && output.find("resumed episode") != std::string::npos)
    {
      // Resuming restored exactly the counters and epsilon of latest.pt.
      std::ostringstream expected;
      expected.precision(17);
      expected << "resumed episode " << before.episode << " total_steps " << before.total_steps << " gradient_steps "
               << before.gradient_steps << " epsilon " << before.epsilon;
      EXPECT_NE(output.find(expected.str()), std::string::npos) << expected.str() << "\n" << output;
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir_.file("run")))
      if (entry.path().filename().string().find(".tmp-") != std::string::npos)
        ++kills_mid_checkpoint;
    kills_in_training += output.find("\nepisode ") != std::string::npos || output.rfind("episode ", 0) == 0;

    // Both checkpoints load, completely (the greedy policy computes every Q-value).
    ASSERT_TRUE(std::filesystem::exists(latest)) << output;
    CheckpointInfo info;
    ASSERT_NO_THROW(info = readCheckpointInfo(latest));
    ASSERT_NO_THROW(GreedyPolicy::load(latest));
    ASSERT_NO_THROW(GreedyPolicy::load(best));
    EXPECT_GE(info.episode, have_checkpoint ? before.episode : 1) << "latest.pt went back";
    // Nothing written is lost: the rows of every checkpointed episode are still there, unchanged.
    const std::string csv = test::readFile(episodes_csv);
    EXPECT_EQ(csv.substr(0, kept_rows.size()), kept_rows) << "rows of checkpointed episodes changed";
    EXPECT_GE(static_cast<int>(test::splitLines(csv).size()) - 1, info.episode) << "a row of a checkpointed episode is missing";
    kept_rows = firstRows(csv, info.episode);
    before = info;
    have_checkpoint = true;
  }
  ASSERT_TRUE(have_checkpoint);
  std::printf("%d kills (%d after an episode of their run, %d left a checkpoint temporary); latest.pt at episode %d\n",
              kKills, kills_in_training, kills_mid_checkpoint, before.episode);
  EXPECT_GE(before.episode, 5) << "the kills left no time to train";

  // Finish: resumed to 3 more episodes, the run equals one that was never killed (but for the wall times).
  const int total = before.episode + 3;
  test::writeFile(dir_.file("final.yaml"), tinyOverrides(total));
  const test::ProcessResult finish = test::runProcess(command("run", "final.yaml", true), 120.0);
  ASSERT_EQ(finish.exit_code, 0) << finish.out << finish.err;
  const test::ProcessResult reference = test::runProcess(command("reference", "final.yaml", false), 120.0);
  ASSERT_EQ(reference.exit_code, 0) << reference.out << reference.err;
  const std::string resumed_csv = test::readFile(episodes_csv);
  const std::string reference_csv = test::readFile(dir_.file("reference/episodes.csv"));
  EXPECT_EQ(static_cast<int>(test::splitLines(resumed_csv).size()), total + 1);
  EXPECT_EQ(withoutColumn(resumed_csv, 10), withoutColumn(reference_csv, 10));
  EXPECT_TRUE(test::readFile(dir_.file("run/steps.csv")) == test::readFile(dir_.file("reference/steps.csv")))
      << "steps.csv differs from the uninterrupted run's";
  const CheckpointInfo a = readCheckpointInfo(latest);
  const CheckpointInfo b = readCheckpointInfo(dir_.file("reference/latest.pt"));
  EXPECT_EQ(a.total_steps, b.total_steps);
  EXPECT_EQ(a.gradient_steps, b.gradient_steps);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.best_reward, b.best_reward);
}

TEST_F(CrashResumeTest, SigintAndSigtermStopCleanlyAndSave)
{
  for (const int signal_number : { SIGINT, SIGTERM })
  {
    SCOPED_TRACE(signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    const std::string run = signal_number == SIGINT ? "sigint" : "sigterm";
    const std::string log = dir_.file(run + ".log");
    const pid_t pid = test::startProcess(command(run, "endless.yaml", false), log);
    ASSERT_TRUE(waitForText(log, "episode 2 ", pid, 60.0)) << test::readFile(log);
    ::kill(pid, signal_number);
    const test::ProcessResult r = test::waitProcess(pid, 30.0);
    const std::string output = test::readFile(log);
    EXPECT_EQ(r.exit_code, 0) << output;
    EXPECT_NE(output.find("stopped on request"), std::string::npos) << output;
    const CheckpointInfo info = readCheckpointInfo(dir_.file(run + "/latest.pt"));
    // latest.pt holds everything up to the stop: the last (cut-short) episode included.
    const auto rows = test::fileLines(dir_.file(run + "/episodes.csv"));
    EXPECT_EQ(static_cast<int>(rows.size()) - 1, info.episode);
    EXPECT_GE(info.episode, 2);
  }
}

TEST_F(CrashResumeTest, ARunDirectoryIsRefusedWithoutResume)
{
  test::writeFile(dir_.file("short.yaml"), tinyOverrides(2));
  ASSERT_EQ(test::runProcess(command("short", "short.yaml", false), 60.0).exit_code, 0);
  const std::string csv = test::readFile(dir_.file("short/episodes.csv"));
  const test::ProcessResult again = test::runProcess(command("short", "short.yaml", false), 60.0);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  EXPECT_EQ(test::readFile(dir_.file("short/episodes.csv")), csv);
}

// snake_train --init-weights: a new run starts from another run's weights and records the file; a file of another
// network is refused with exit status 2 naming it, before the run directory is made.
TEST_F(CrashResumeTest, InitWeightsStartsANewRunFromAnotherRunsWeights)
{
  test::writeFile(dir_.file("short.yaml"), tinyOverrides(2));
  ASSERT_EQ(test::runProcess(command("source", "short.yaml", false), 60.0).exit_code, 0);
  const std::string weights = dir_.file("source/latest.pt");

  std::vector<std::string> warm = command("warm", "short.yaml", false);
  warm.insert(warm.end(), { "--init-weights", weights });
  const test::ProcessResult started = test::runProcess(warm, 60.0);
  ASSERT_EQ(started.exit_code, 0) << started.err;
  const CheckpointInfo info = readCheckpointInfo(dir_.file("warm/latest.pt"));
  EXPECT_EQ(info.episode, 2);
  EXPECT_NE(info.config_yaml.find(weights), std::string::npos) << info.config_yaml;

  std::string wide = tinyOverrides(2);
  wide.replace(wide.find("hidden_units: 8"), 15, "hidden_units: 16");
  test::writeFile(dir_.file("wide.yaml"), wide);
  std::vector<std::string> refused = command("refused", "wide.yaml", false);
  refused.insert(refused.end(), { "--init-weights", weights });
  const test::ProcessResult refusal = test::runProcess(refused, 60.0);
  EXPECT_EQ(refusal.exit_code, 2);
  EXPECT_NE(refusal.err.find(weights + ": the checkpoint's network ("), std::string::npos) << refusal.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.file("refused")));
}

}  // namespace
}  // namespace snake_ddqn
