#include "snake_ddqn/agent/trainer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/common/csv_log.h"
#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/rl/epsilon_schedule.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/agent/replay_archive.h"
#include "snake_ddqn/rl/replay_memory.h"
#include "snake_ddqn/rl/state_encoding.h"
#include "snake_ddqn/agent/torch_threads.h"

namespace snake_ddqn
{
namespace
{
// Generator streams derived from the one configured seed.
constexpr std::uint64_t kEnvStream = 1;      // episode seeds for Environment::reset
constexpr std::uint64_t kExploreStream = 2;  // epsilon-greedy draws
constexpr std::uint64_t kReplayStream = 3;   // replay batch sampling
constexpr std::uint64_t kTorchStream = 4;    // torch::manual_seed (network initialisation)

const std::vector<std::string> kEpisodeColumns = { "episode",   "total_steps", "epsilon",    "reward",
                                                   "steps",     "reached_goal", "truncated", "failed",
                                                   "mean_loss", "mean_max_q",  "wall_time",  "sim_time" };
const std::vector<std::string> kStepColumns = { "step", "episode", "action", "reward", "epsilon", "loss", "max_q" };

double seconds(std::chrono::steady_clock::duration d)
{
  return std::chrono::duration<double>(d).count();
}

torch::Tensor torchGeneratorState()
{
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  return gen.get_state();
}

void setTorchGeneratorState(const torch::Tensor& state)
{
  auto gen = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(gen.mutex());
  gen.set_state(state);
}

/// The files that make a directory "hold a run".
const char* const kRunFiles[] = { "latest.pt", "best.pt", "episodes.csv", "steps.csv" };

/// Keeps the header line and the complete rows of CSV file `path` whose first column is at most `limit`;
/// drops the rest (rows after a checkpoint, a row cut off mid-line). Returns the rows dropped (0 and no
/// rewrite when nothing is to drop or the file is absent).
long long trimCsv(const std::string& path, double limit)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return 0;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t keep = 0;  // bytes kept
  long long dropped = 0;
  std::size_t pos = 0;
  bool header = true, cut = false;
  while (pos < text.size())
  {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
    {
      ++dropped;  // no newline: cut off by a kill
      break;
    }
    if (!header && !cut)
    {
      char* parsed_end = nullptr;
      const double first = std::strtod(text.c_str() + pos, &parsed_end);
      cut = parsed_end == text.c_str() + pos || *parsed_end != ',' || !(first <= limit);
    }
    if (header || !cut)
      keep = end + 1;
    else
      ++dropped;
    header = false;
    pos = end + 1;
  }
  if (dropped > 0)
    writeFileAtomically(path, text.substr(0, keep));
  return dropped;
}

/// Runs Environment::step on a thread of its own, one call at a time: the physics of the next step then
/// overlaps the gradient step of this one. start() and wait() are called from one thread only.
class StepThread
{
public:
  explicit StepThread(Environment& env) : env_(env), thread_([this] { loop(); }) {}
  ~StepThread()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  StepThread(const StepThread&) = delete;
  StepThread& operator=(const StepThread&) = delete;

  void start(int action)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      action_ = action;
      job_ = Job::REQUESTED;
    }
    started_ = true;
    wake_.notify_all();
  }
  bool started() const { return started_; }
  /// The result of the step started last; rethrows what env.step threw.
  StepResult wait()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return job_ == Job::DONE; });
    job_ = Job::NONE;
    started_ = false;
    if (error_)
    {
      std::exception_ptr error = error_;
      error_ = nullptr;
      std::rethrow_exception(error);
    }
    return result_;
  }

private:
  enum class Job { NONE, REQUESTED, DONE };
  void loop()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;)
    {
      wake_.wait(lock, [this] { return quit_ || job_ == Job::REQUESTED; });
      if (quit_)
        return;
      const int action = action_;
      lock.unlock();
      StepResult result;
      std::exception_ptr error;
      try
      {
        result = env_.step(action);
      }
      catch (...)
      {
        error = std::current_exception();
      }
      lock.lock();
      result_ = result;
      error_ = error;
      job_ = Job::DONE;
      done_.notify_all();
    }
  }

  Environment& env_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Job job_ = Job::NONE;
  bool quit_ = false;
  bool started_ = false;  // owner thread only
  int action_ = 0;
  StepResult result_;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once every other member exists
};

/// Waits for a step still running when runEpisode leaves by an exception (the environment must be idle
/// before anyone touches it again).
struct StepThreadDrain
{
  StepThread* step_thread;
  ~StepThreadDrain()
  {
    if (step_thread && step_thread->started())
    {
      try
      {
        step_thread->wait();
      }
      catch (...)
      {
      }
    }
  }
};
}  // namespace

struct Trainer::Impl
{
  Impl(const AgentConfig& a, const TrainingConfig& t, Environment& e)
    : agent_config(a)
    , training(t)
    , env(e)
    , schedule(a.epsilon_initial, a.epsilon_final, a.epsilon_decay_steps, a.epsilon_update_every)
    , memory(a.replay_capacity, e.encoder()->codeCount())
  {
  }

  AgentConfig agent_config;
  TrainingConfig training;
  Environment& env;
  EpsilonSchedule schedule;
  ReplayMemory memory;
  std::unique_ptr<DdqnAgent> agent;
  std::mt19937_64 env_rng, explore_rng, replay_rng;

  int episode = 0;
  long long total_steps = 0;
  long long gradient_steps = 0;
  int failed_episodes = 0;
  bool resumed = false;
  bool output_open = false;
  bool diverged = false;
  int latest_episode = -1;  ///< episode of the latest.pt on disk (written or resumed from); -1 none
  int best_episode = -1;    ///< episode of the best.pt written by this process; -1 none
  int lock_fd = -1;         ///< flock on <output_dir>/.lock
  OutputDirReport report;
  double best_reward = -std::numeric_limits<double>::infinity();
  double last_episode_reward = 0.0;
  double total_wall_time = 0.0;
  double total_sim_time = 0.0;
  std::deque<double> recent_rewards, recent_steps;

  std::function<void(const StepRecord&)> step_callback;
  std::function<void(const EpisodeRecord&)> episode_callback;
  std::unique_ptr<CsvLog> episode_log, step_log;
  std::unique_ptr<StepThread> step_thread;  ///< the overlapped loop's physics thread (created on first use)
  std::vector<int> episode_actions;         ///< actions of the running episode (to replay it)
  long long speculative_steps = 0;          ///< steps started on step_thread before their action was final
  long long redone_steps = 0;               ///< of those, steps whose action changed: replayed, then redone

  std::string path(const char* name) const { return (std::filesystem::path(training.output_dir) / name).string(); }
  double epsilonNow() const { return schedule.value(total_steps); }

  ~Impl()
  {
    if (lock_fd >= 0)
      ::close(lock_fd);
  }
  void save(const std::string& file);
  void openLogs();
  OutputDirReport openOutputDir();
  /// openOutputDir once the lock is held: the checks, the clean-up, the probe, the logs.
  void prepareLockedOutputDir();
  /// Stops learning: throws TrainingDivergedError naming the step and the checkpoints kept.
  [[noreturn]] void diverge(const std::string& what);
  /// Runs one episode; returns true when it was cut short by should_stop.
  bool runEpisode(const std::function<bool()>& should_stop);
  /// The physics thread of the overlapped loop, or null when training runs sequentially.
  StepThread* overlapThread();
};

StepThread* Trainer::Impl::overlapThread()
{
  if (!training.overlap_physics || !env.deterministicReplay())
    return nullptr;
  if (!step_thread)
    step_thread = std::make_unique<StepThread>(env);
  return step_thread.get();
}

void Trainer::Impl::diverge(const std::string& what)
{
  diverged = true;
  std::ostringstream msg;
  msg << "training: learning diverged at environment step " << total_steps << " (episode " << episode + 1
      << ", gradient step " << gradient_steps << "): " << what << ". Learning stopped; ";
  if (latest_episode >= 0)
    msg << "the last good checkpoint " << path("latest.pt") << " (episode " << latest_episode << ")";
  else
    msg << "no latest.pt had been written yet";
  if (best_episode >= 0)
    msg << " and best.pt (episode " << best_episode << ")";
  msg << " are kept as they were. Lower agent.learning_rate or set agent.grad_clip_norm, then resume";
  throw TrainingDivergedError(msg.str());
}

OutputDirReport Trainer::Impl::openOutputDir()
{
  if (output_open)
    return report;
  namespace fs = std::filesystem;
  const std::string where = "training: key 'output_dir': value '" + training.output_dir + "' is invalid: expected ";
  std::error_code ec;
  fs::create_directories(training.output_dir, ec);
  if (ec)
    throw ConfigError(where + "a directory that can be created (" + ec.message() + ")");
  if (lock_fd < 0)
  {
    const std::string lock_path = path(".lock");
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw ConfigError(where + "a writable directory (cannot create " + lock_path + ": " + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
    {
      ::close(fd);
      throw ConfigError(where + "a directory no other training process uses (another one holds " + lock_path + ")");
    }
    lock_fd = fd;
  }
  try
  {
    prepareLockedOutputDir();
  }
  catch (...)
  {
    ::close(lock_fd);  // a refused directory is not kept locked
    lock_fd = -1;
    throw;
  }
  output_open = true;
  return report;
}

void Trainer::Impl::prepareLockedOutputDir()
{
  namespace fs = std::filesystem;
  const std::string where = "training: key 'output_dir': value '" + training.output_dir + "' is invalid: expected ";
  std::error_code ec;
  if (!resumed)
  {
    std::string found;
    for (const char* name : kRunFiles)
      if (fs::exists(path(name)))
        found += (found.empty() ? "" : ", ") + std::string(name);
    if (!found.empty())
      throw ConfigError("training: key 'output_dir': '" + training.output_dir + "' already holds a run (" + found +
                        "): it is not overwritten. Resume it (train_node: ~resume true, launch argument "
                        "resume:=true) or choose another output_dir");
  }
  // Temporaries of a writer killed mid-checkpoint (we hold the lock: no live writer owns them).
  for (const auto& entry : fs::directory_iterator(training.output_dir, ec))
  {
    const std::string name = entry.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos)
      report.removed_temporaries.push_back(name);
  }
  for (const std::string& name : report.removed_temporaries)
    fs::remove(path(name.c_str()), ec);
  // A probe checkpoint of full size: an unwritable directory or a full disk fails now, not hours later.
  const std::string probe = path(".write_probe.pt");
  try
  {
    save(probe);
  }
  catch (const CheckpointError& e)
  {
    throw ConfigError(where + "a directory with room for checkpoints: the probe write failed: " + e.what());
  }
  fs::remove(probe, ec);
  if (resumed)
  {
    report.episode_rows_dropped = static_cast<int>(trimCsv(path("episodes.csv"), episode));
    report.step_rows_dropped = trimCsv(path("steps.csv"), static_cast<double>(total_steps));
  }
  openLogs();
}

void Trainer::Impl::openLogs()
{
  try
  {
    if (!episode_log)
      episode_log = std::make_unique<CsvLog>(path("episodes.csv"), kEpisodeColumns);
    if (training.step_log && !step_log)
      step_log = std::make_unique<CsvLog>(path("steps.csv"), kStepColumns);
  }
  catch (const std::runtime_error& e)
  {
    throw ConfigError(std::string("training: output_dir: ") + e.what());
  }
}

void Trainer::Impl::save(const std::string& file)
{
  if (diverged)
    throw TrainingDivergedError("training: learning diverged: " + file + " is not written from that state");
  if (!agent->finite())
    diverge("a weight or an Adam moment is NaN or infinite; " + file + " was not written");
  torch::serialize::OutputArchive archive;
  agent->save(archive);

  torch::serialize::OutputArchive meta;
  meta.write("episode", c10::IValue(static_cast<int64_t>(episode)));
  meta.write("total_steps", c10::IValue(static_cast<int64_t>(total_steps)));
  meta.write("gradient_steps", c10::IValue(static_cast<int64_t>(gradient_steps)));
  meta.write("epsilon", c10::IValue(epsilonNow()));
  meta.write("best_reward", c10::IValue(best_reward));
  meta.write("last_episode_reward", c10::IValue(last_episode_reward));
  meta.write("total_wall_time", c10::IValue(total_wall_time));
  meta.write("total_sim_time", c10::IValue(total_sim_time));
  meta.write("replay_size", c10::IValue(static_cast<int64_t>(memory.size())));
  meta.write("failed_episodes", c10::IValue(static_cast<int64_t>(failed_episodes)));
  meta.write("replay_next_slot", c10::IValue(static_cast<int64_t>(memory.nextSlot())));
  meta.write("config_yaml", c10::IValue(ddqnConfigToYaml(agent_config, training)));
  archive.write("meta", meta);

  torch::serialize::OutputArchive rng;
  rng.write("env", c10::IValue(rngToText(env_rng)));
  rng.write("explore", c10::IValue(rngToText(explore_rng)));
  rng.write("replay", c10::IValue(rngToText(replay_rng)));
  rng.write("torch", torchGeneratorState(), /*is_buffer=*/true);
  archive.write("rng", rng);

  // The replay memory, oldest first, as compact columns.
  torch::serialize::OutputArchive replay;
  writeReplay(memory, replay);
  archive.write("replay", replay);

  torch::serialize::OutputArchive stats;
  stats.write("recent_rewards", torch::tensor(std::vector<double>(recent_rewards.begin(), recent_rewards.end()),
                                              torch::kFloat64),
              true);
  stats.write("recent_steps",
              torch::tensor(std::vector<double>(recent_steps.begin(), recent_steps.end()), torch::kFloat64), true);
  archive.write("stats", stats);

  writeCheckpointFile(file, agent->shape(), archive);
}

bool Trainer::Impl::runEpisode(const std::function<bool()>& should_stop)
{
  const auto wall_start = std::chrono::steady_clock::now();
  const int this_episode = episode + 1;
  const std::uint64_t episode_seed = env_rng();
  Observation state = env.reset(episode_seed);
  EpisodeRecord rec;
  rec.episode = this_episode;
  double loss_sum = 0.0;
  int loss_count = 0;
  double max_q_sum = 0.0;
  bool interrupted = false;
  StepRecord step_rec;
  double row[12];

  // The overlapped loop (training.overlap_physics): after env.step of step t, the draws of step t+1's
  // epsilon-greedy choice are made (they do not depend on the weights) and its physics starts on
  // step_thread, with the greedy action of the weights *before* step t's gradient step. After that gradient
  // step the action is chosen again exactly as the sequential loop does; if it differs (the update changed
  // the greedy action), the speculative step is discarded: the episode is replayed from reset(seed) and the
  // step redone. So every record, weight and checkpoint is bit-identical to the sequential loop's.
  StepThread* const overlap = overlapThread();
  const StepThreadDrain drain{ overlap };
  episode_actions.clear();
  double sim_time_before_speculation = 0.0;  // simulated time before a step that an interrupt discards [s]

  double epsilon = epsilonNow();
  double max_q = 0.0;
  int action = agent->act(state, epsilon, explore_rng, &max_q);
  StepResult next_result;
  bool have_next_result = false;
  std::mt19937_64 next_explore_rng;  // the next step's exploration draws, before they are adopted
  for (;;)
  {
    StepResult result = have_next_result ? next_result : env.step(action);
    have_next_result = false;
    episode_actions.push_back(action);
    if (!std::isfinite(result.reward))
      result.failed = true;  // learning from it would turn every weight into NaN: handled like a blow-up
    ++rec.steps;
    ++total_steps;
    const bool step_limit = training.max_total_steps > 0 && total_steps >= training.max_total_steps;
    const bool truncated =
        !result.terminated && !result.failed && (result.truncated || rec.steps >= training.max_episode_steps || step_limit);
    if (!result.failed)
    {
      // A blown-up simulation gives no meaningful next state: that transition is not learned from.
      Transition t;
      t.state = state;
      t.action = static_cast<std::int8_t>(action);
      t.reward = static_cast<float>(result.reward);
      t.next_state = result.next_observation;
      t.flags = static_cast<std::uint8_t>((result.terminated ? kTerminated : 0) | (truncated ? kTruncated : 0));
      memory.push(t);
    }
    const bool episode_ends = result.terminated || result.failed || truncated;

    bool speculating = false;
    double next_epsilon = 0.0;
    int next_random_action = -1, speculative_action = -1;
    if (overlap && !episode_ends)
    {
      next_epsilon = epsilonNow();
      next_explore_rng = explore_rng;  // adopted only if the episode goes on, as the sequential loop draws
      next_random_action = agent->drawExploration(next_epsilon, next_explore_rng);
      speculative_action =
          next_random_action >= 0 ? next_random_action : agent->greedyAction(result.next_observation);
      sim_time_before_speculation = env.info().sim_time.value_or(0.0);
      overlap->start(speculative_action);
      speculating = true;
      ++speculative_steps;
    }

    double loss = std::numeric_limits<double>::quiet_NaN();
    if (memory.size() >= agent_config.min_replay_size)
    {
      for (int k = 0; k < agent_config.gradient_steps_per_env_step; ++k)
      {
        loss = agent->trainStep(memory, replay_rng);
        if (!std::isfinite(loss))
          diverge(std::string("the TD loss is ") + (std::isnan(loss) ? "NaN" : "infinite") +
                  " (no gradient step was taken with it)");
        ++gradient_steps;
      }
      loss_sum += loss;
      ++loss_count;
    }
    rec.reward += result.reward;
    max_q_sum += max_q;

    int next_action = -1;
    double next_max_q = 0.0;
    if (speculating)
    {
      // The choice the sequential loop makes here, with the weights after this step's gradient step.
      const int greedy = agent->greedyAction(result.next_observation, &next_max_q);
      next_action = next_random_action >= 0 ? next_random_action : greedy;
      next_result = overlap->wait();
      if (next_action != speculative_action)
      {
        ++redone_steps;
        env.reset(episode_seed);
        for (const int taken : episode_actions)
          env.step(taken);
        next_result = env.step(next_action);
      }
    }

    step_rec.step = total_steps;
    step_rec.episode = this_episode;
    step_rec.action = action;
    step_rec.reward = result.reward;
    step_rec.epsilon = epsilon;
    step_rec.loss = loss;
    step_rec.max_q = max_q;
    if (step_log)
    {
      row[0] = static_cast<double>(step_rec.step);
      row[1] = step_rec.episode;
      row[2] = step_rec.action;
      row[3] = step_rec.reward;
      row[4] = step_rec.epsilon;
      row[5] = step_rec.loss;
      row[6] = step_rec.max_q;
      step_log->row(row, 7);
    }
    if (step_callback)
      step_callback(step_rec);

    if (result.terminated || result.failed || truncated)
    {
      rec.reached_goal = result.terminated;
      rec.failed = result.failed;
      rec.truncated = truncated;
      break;
    }
    if (should_stop && should_stop())
    {
      interrupted = true;
      rec.truncated = true;
      break;
    }
    state = result.next_observation;
    if (speculating)
    {
      explore_rng = next_explore_rng;
      epsilon = next_epsilon;
      max_q = next_max_q;
      action = next_action;
      have_next_result = true;
    }
    else
    {
      epsilon = epsilonNow();
      action = agent->act(state, epsilon, explore_rng, &max_q);
    }
  }

  episode = this_episode;
  if (rec.failed)
    ++failed_episodes;
  rec.failed_episodes = failed_episodes;
  rec.interrupted = interrupted;
  rec.total_steps = total_steps;
  rec.epsilon = epsilonNow();
  rec.mean_loss = loss_count ? loss_sum / loss_count : std::numeric_limits<double>::quiet_NaN();
  rec.mean_max_q = rec.steps ? max_q_sum / rec.steps : 0.0;
  // An interrupt after a speculative step: that step is not part of the episode.
  rec.sim_time = interrupted && overlap ? sim_time_before_speculation : env.info().sim_time.value_or(0.0);
  last_episode_reward = rec.reward;

  if (episode % agent_config.target_update_episodes == 0)
  {
    agent->syncTarget();
    rec.target_synced = true;
  }
  recent_rewards.push_back(rec.reward);
  recent_steps.push_back(rec.steps);
  while (static_cast<int>(recent_rewards.size()) > training.rolling_window)
  {
    recent_rewards.pop_front();
    recent_steps.pop_front();
  }
  double sum_r = 0.0, sum_s = 0.0;
  for (std::size_t i = 0; i < recent_rewards.size(); ++i)
  {
    sum_r += recent_rewards[i];
    sum_s += recent_steps[i];
  }
  rec.rolling_window = static_cast<int>(recent_rewards.size());
  rec.rolling_mean_reward = sum_r / rec.rolling_window;
  rec.rolling_mean_steps = sum_s / rec.rolling_window;

  rec.wall_time = seconds(std::chrono::steady_clock::now() - wall_start);
  total_wall_time += rec.wall_time;
  total_sim_time += rec.sim_time;
  rec.total_wall_time = total_wall_time;
  rec.total_sim_time = total_sim_time;

  // The paper's model selection: the highest episodic reward so far. A cut-short episode does not count.
  const bool new_best = !interrupted && rec.reward > best_reward;
  const bool checkpoint = episode % training.checkpoint_every == 0;
  if (new_best)
  {
    best_reward = rec.reward;
    rec.new_best = true;
  }

  // The episode's rows reach the files before any checkpoint that counts it: after a kill the logs hold at
  // least what latest.pt holds, and resuming drops the rest.
  row[0] = rec.episode;
  row[1] = static_cast<double>(rec.total_steps);
  row[2] = rec.epsilon;
  row[3] = rec.reward;
  row[4] = rec.steps;
  row[5] = rec.reached_goal;
  row[6] = rec.truncated;
  row[7] = rec.failed;
  row[8] = rec.mean_loss;
  row[9] = rec.mean_max_q;
  row[10] = rec.wall_time;
  row[11] = rec.sim_time;
  episode_log->row(row, 12);
  if (new_best || checkpoint)
  {
    episode_log->sync();
    if (step_log)
      step_log->sync();
  }
  else
  {
    episode_log->flush();
    if (step_log)
      step_log->flush();
  }
  if (new_best)
  {
    save(path("best.pt"));
    best_episode = episode;
  }
  if (checkpoint)
  {
    save(path("latest.pt"));
    latest_episode = episode;
  }
  if (episode_callback)
    episode_callback(rec);
  return interrupted;
}

Trainer::Trainer(const AgentConfig& agent, const TrainingConfig& training, Environment& env)
{
  agent.validate();
  training.validate();
  if (!env.encoder())
    throw ConfigError("Trainer: the environment has no observation encoder");
  if (env.actionCount() < 1 || env.actionCount() > 127)
    throw ConfigError("Trainer: the environment has " + std::to_string(env.actionCount()) +
                      " actions: expected 1..127");
  impl_ = std::make_unique<Impl>(agent, training, env);
  Impl& m = *impl_;
  configureTorchThreads(training.threads, training.interop_threads);
  m.env_rng.seed(streamSeed(training.seed, kEnvStream));
  m.explore_rng.seed(streamSeed(training.seed, kExploreStream));
  m.replay_rng.seed(streamSeed(training.seed, kReplayStream));
  torch::manual_seed(streamSeed(training.seed, kTorchStream));
  m.agent = std::make_unique<DdqnAgent>(agent, env.actionCount(), env.encoder());
}

Trainer::~Trainer() = default;

void Trainer::setStepCallback(std::function<void(const StepRecord&)> callback)
{
  impl_->step_callback = std::move(callback);
}

void Trainer::setEpisodeCallback(std::function<void(const EpisodeRecord&)> callback)
{
  impl_->episode_callback = std::move(callback);
}

void Trainer::resume(const std::string& checkpoint_path)
{
  Impl& m = *impl_;
  if (m.output_open)
    throw std::logic_error("Trainer::resume: call it before openOutputDir() or run()");
  torch::serialize::InputArchive archive;
  const NetworkShape stored = readCheckpointFile(checkpoint_path, archive);
  checkShape(checkpoint_path, stored, m.agent->shape());

  // Everything is read into temporaries first, so a bad file leaves the trainer unchanged.
  auto agent = std::make_unique<DdqnAgent>(m.agent_config, m.agent->actions(), m.env.encoder());
  agent->load(archive, checkpoint_path);
  try
  {
    torch::serialize::InputArchive meta = checkpointSection(archive, "meta", checkpoint_path);
    torch::serialize::InputArchive rng = checkpointSection(archive, "rng", checkpoint_path);
    torch::serialize::InputArchive replay = checkpointSection(archive, "replay", checkpoint_path);
    torch::serialize::InputArchive stats = checkpointSection(archive, "stats", checkpoint_path);

    const long long episode = checkpointInt(meta, "episode", checkpoint_path);
    const long long total_steps = checkpointInt(meta, "total_steps", checkpoint_path);
    const long long gradient_steps = checkpointInt(meta, "gradient_steps", checkpoint_path);
    const double best_reward = checkpointDouble(meta, "best_reward", checkpoint_path);
    const double last_reward = checkpointDouble(meta, "last_episode_reward", checkpoint_path);
    const double wall = checkpointDouble(meta, "total_wall_time", checkpoint_path);
    const double sim = checkpointDouble(meta, "total_sim_time", checkpoint_path);
    c10::IValue next_value;  // absent in checkpoints written before the slot layout was stored
    const long long replay_next =
        meta.try_read("replay_next_slot", next_value) && next_value.isInt() ? next_value.toInt() : -1;
    c10::IValue failed_value;  // absent in checkpoints written before it was counted
    const long long failed =
        meta.try_read("failed_episodes", failed_value) && failed_value.isInt() ? failed_value.toInt() : 0;
    if (episode < 0 || total_steps < 0 || gradient_steps < 0 || episode > std::numeric_limits<int>::max() ||
        failed < 0 || failed > episode)
      throw CheckpointError(checkpoint_path + ": the checkpoint's counters are invalid");

    std::mt19937_64 env_rng, explore_rng, replay_rng;
    try
    {
      rngFromText(checkpointString(rng, "env", checkpoint_path), env_rng);
      rngFromText(checkpointString(rng, "explore", checkpoint_path), explore_rng);
      rngFromText(checkpointString(rng, "replay", checkpoint_path), replay_rng);
    }
    catch (const std::invalid_argument& e)
    {
      throw CheckpointError(checkpoint_path + ": a generator state is corrupt: " + e.what());
    }
    const torch::Tensor torch_state = checkpointTensor(rng, "torch", checkpoint_path, torch::kUInt8);

    const StoredReplay stored =
        readReplay(replay, checkpoint_path, agent->encoder(), agent->actions(), m.agent_config.replay_capacity);
    const std::vector<Transition>& transitions = stored.transitions;
    const long long n = stored.stored;
    const bool dropped = n > m.agent_config.replay_capacity;  // the oldest did not fit
    const torch::Tensor recent_r = checkpointTensor(stats, "recent_rewards", checkpoint_path, torch::kFloat64);
    const torch::Tensor recent_s = checkpointTensor(stats, "recent_steps", checkpoint_path, torch::kFloat64);
    if (recent_r.numel() != recent_s.numel())
      throw CheckpointError(checkpoint_path + ": the rolling statistics differ in length");

    // Commit.
    m.agent = std::move(agent);
    m.episode = static_cast<int>(episode);
    m.total_steps = total_steps;
    m.gradient_steps = gradient_steps;
    m.failed_episodes = static_cast<int>(failed);
    m.resumed = true;
    std::error_code ec;
    if (std::filesystem::equivalent(checkpoint_path, m.path("latest.pt"), ec))
      m.latest_episode = static_cast<int>(episode);
    m.best_reward = best_reward;
    m.last_episode_reward = last_reward;
    m.total_wall_time = wall;
    m.total_sim_time = sim;
    m.env_rng = env_rng;
    m.explore_rng = explore_rng;
    m.replay_rng = replay_rng;
    setTorchGeneratorState(torch_state);
    // The ring's slot layout too (checkpoints before it was stored: oldest first), when it fits this ring.
    if (replay_next >= 0 && replay_next < m.agent_config.replay_capacity && !dropped &&
        (n == m.agent_config.replay_capacity || replay_next == n % m.agent_config.replay_capacity))
      m.memory.assign(transitions, static_cast<int>(replay_next));
    else
      m.memory.assign(transitions);
    m.recent_rewards.assign(recent_r.data_ptr<double>(), recent_r.data_ptr<double>() + recent_r.numel());
    m.recent_steps.assign(recent_s.data_ptr<double>(), recent_s.data_ptr<double>() + recent_s.numel());
    while (static_cast<int>(m.recent_rewards.size()) > m.training.rolling_window)
    {
      m.recent_rewards.pop_front();
      m.recent_steps.pop_front();
    }
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(checkpoint_path + ": the checkpoint cannot be read: " + e.what_without_backtrace());
  }
}

OutputDirReport Trainer::openOutputDir()
{
  return impl_->openOutputDir();
}

StopReason Trainer::run(const std::function<bool()>& should_stop)
{
  Impl& m = *impl_;
  if (m.diverged)
    throw TrainingDivergedError("training: learning diverged earlier: resume from a good checkpoint in a new trainer");
  m.openOutputDir();
  StopReason reason = StopReason::EPISODES;
  for (;;)
  {
    if (m.episode >= m.training.episodes)
    {
      reason = StopReason::EPISODES;
      break;
    }
    if (m.training.max_total_steps > 0 && m.total_steps >= m.training.max_total_steps)
    {
      reason = StopReason::STEPS;
      break;
    }
    if (should_stop && should_stop())
    {
      reason = StopReason::REQUESTED;
      break;
    }
    if (m.runEpisode(should_stop))
    {
      reason = StopReason::REQUESTED;
      break;
    }
  }
  m.save(m.path("latest.pt"));
  m.latest_episode = m.episode;
  return reason;
}

void Trainer::saveCheckpoint(const std::string& path) const
{
  impl_->save(path);
}

int Trainer::episode() const
{
  return impl_->episode;
}

long long Trainer::totalSteps() const
{
  return impl_->total_steps;
}

double Trainer::epsilon() const
{
  return impl_->epsilonNow();
}

double Trainer::bestReward() const
{
  return impl_->best_reward;
}

int Trainer::failedEpisodes() const
{
  return impl_->failed_episodes;
}

long long Trainer::gradientSteps() const
{
  return impl_->gradient_steps;
}

long long Trainer::speculativeSteps() const
{
  return impl_->speculative_steps;
}

long long Trainer::redoneSteps() const
{
  return impl_->redone_steps;
}

const std::string& Trainer::outputDir() const
{
  return impl_->training.output_dir;
}

const AgentConfig& Trainer::agentConfig() const
{
  return impl_->agent_config;
}

const TrainingConfig& Trainer::trainingConfig() const
{
  return impl_->training;
}

int Trainer::greedyAction(const Observation& observation) const
{
  return impl_->agent->greedyAction(observation);
}

}  // namespace snake_ddqn
