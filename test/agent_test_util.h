// Shared fixtures of the agent tests: small configs for fast runs on the tiny environment, temp dirs.
#ifndef SNAKE_DDQN_TEST_AGENT_TEST_UTIL_H
#define SNAKE_DDQN_TEST_AGENT_TEST_UTIL_H

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/agent/trainer.h"

namespace snake_ddqn
{
namespace test
{
/// A fresh empty directory for one test, removed by the destructor.
class TempDir
{
public:
  explicit TempDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            ("snake_ddqn_" + name + "_" + std::to_string(::getpid())))
  {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string path() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

/// The paper's agent scaled down for short runs: the same algorithm, smaller memory and warm-up.
inline AgentConfig smallAgent()
{
  AgentConfig a;
  a.min_replay_size = 64;
  a.batch_size = 32;
  a.replay_capacity = 2000;
  a.epsilon_decay_steps = 500;
  a.target_update_episodes = 5;
  return a;
}

inline TrainingConfig smallTraining(const std::string& dir, int episodes = 10)
{
  TrainingConfig t;
  t.episodes = episodes;
  t.max_episode_steps = 20;
  t.checkpoint_every = 5;
  t.seed = 3;
  t.output_dir = dir;
  return t;
}

/// The CheckpointError message of `f`, or "" when it succeeds (another exception propagates).
template <typename F>
std::string checkpointErrorOf(F f)
{
  try
  {
    f();
  }
  catch (const CheckpointError& e)
  {
    return e.what();
  }
  return "";
}

inline bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

inline std::string readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline void writeFile(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

/// The lines of `text`, without their newlines.
inline std::vector<std::string> splitLines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

/// The lines of the file at `path`.
inline std::vector<std::string> fileLines(const std::string& path)
{
  return splitLines(readFile(path));
}

/// Equal, or both NaN (a loss is NaN when no gradient step ran).
inline bool sameDouble(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

/// Every step and episode record of one Trainer::run.
struct Recorded
{
  std::vector<StepRecord> steps;
  std::vector<EpisodeRecord> episodes;
};

inline Recorded record(Trainer& trainer, const std::function<bool()>& should_stop = {})
{
  Recorded run;
  trainer.setStepCallback([&run](const StepRecord& r) { run.steps.push_back(r); });
  trainer.setEpisodeCallback([&run](const EpisodeRecord& r) { run.episodes.push_back(r); });
  trainer.run(should_stop);
  return run;
}

}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_AGENT_TEST_UTIL_H
