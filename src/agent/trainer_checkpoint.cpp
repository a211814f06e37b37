// The trainer's whole state in a checkpoint: weights and Adam moments (DdqnAgent), the counters
// (TrainingState, section "meta"), the generators ("rng"), the replay memory ("replay") and the rolling
// statistics ("stats").
#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <vector>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/agent/replay_archive.h"
#include "trainer_impl.h"

namespace snake_ddqn
{
namespace
{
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

torch::Tensor doubles(const std::deque<double>& values)
{
  return torch::tensor(std::vector<double>(values.begin(), values.end()), torch::kFloat64);
}
}  // namespace

void Trainer::Impl::save(const std::string& file)
{
  if (diverged)
    throw TrainingDivergedError("training: learning diverged: " + file + " is not written from that state");
  if (!agent->finite())
    diverge("a weight or an Adam moment is NaN or infinite; " + file + " was not written");
  torch::serialize::OutputArchive archive;
  agent->save(archive);

  TrainingState state = progress;
  state.epsilon = epsilonNow();
  state.replay_size = memory.size();
  state.replay_next_slot = memory.nextSlot();
  state.config_yaml = ddqnConfigToYaml(agent_config, training);
  state.observation = env.encoder()->name();
  state.sensing = env.sensingRecord();
  torch::serialize::OutputArchive meta;
  writeTrainingState(state, meta);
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
  stats.write("recent_rewards", doubles(recent_rewards), true);
  stats.write("recent_steps", doubles(recent_steps), true);
  archive.write("stats", stats);

  writeCheckpointFile(file, agent->shape(), archive);
}

void Trainer::Impl::initWeights(const std::string& path)
{
  torch::serialize::InputArchive archive;
  const CheckpointInfo info = readCheckpointInfo(path, archive);
  checkShape(path, info.shape, agent->shape());
  checkObservation(path, info.observation, *env.encoder());
  checkSensing(path, info.sensing, env.sensingRecord());
  torch::serialize::InputArchive online = checkpointSection(archive, "online", path);
  loadParameters(agent->online(), online, path + " (online net)");
  agent->syncTarget();
}

void Trainer::Impl::resume(const std::string& checkpoint_path)
{
  if (run_dir.isOpen())
    throw std::logic_error("Trainer::resume: call it before openOutputDir() or run()");
  torch::serialize::InputArchive archive;
  CheckpointKind kind = CheckpointKind::TRAINING;
  const NetworkShape stored = readCheckpointFile(checkpoint_path, archive, &kind);
  if (kind == CheckpointKind::POLICY)
    throw CheckpointError(checkpoint_path + ": is a policy file (snake_export_policy): it holds no training state; "
                          "resume from the run's latest.pt");
  checkShape(checkpoint_path, stored, agent->shape());

  // Everything is read into temporaries first, so a bad file leaves the trainer unchanged.
  auto loaded = std::make_unique<DdqnAgent>(agent_config, agent->actions(), env.encoder());
  loaded->load(archive, checkpoint_path);
  try
  {
    torch::serialize::InputArchive meta = checkpointSection(archive, "meta", checkpoint_path);
    torch::serialize::InputArchive rng = checkpointSection(archive, "rng", checkpoint_path);
    torch::serialize::InputArchive replay = checkpointSection(archive, "replay", checkpoint_path);
    torch::serialize::InputArchive stats = checkpointSection(archive, "stats", checkpoint_path);

    const TrainingState state = readTrainingState(meta, checkpoint_path);
    checkObservation(checkpoint_path, state.observation, *env.encoder());
    checkSensing(checkpoint_path, state.sensing, env.sensingRecord());

    std::mt19937_64 env_gen, explore_gen, replay_gen;
    try
    {
      rngFromText(checkpointString(rng, "env", checkpoint_path), env_gen);
      rngFromText(checkpointString(rng, "explore", checkpoint_path), explore_gen);
      rngFromText(checkpointString(rng, "replay", checkpoint_path), replay_gen);
    }
    catch (const std::invalid_argument& e)
    {
      throw CheckpointError(checkpoint_path + ": a generator state is corrupt: " + e.what());
    }
    const torch::Tensor torch_state = checkpointTensor(rng, "torch", checkpoint_path, torch::kUInt8);

    const StoredReplay stored =
        readReplay(replay, checkpoint_path, loaded->encoder(), loaded->actions(), agent_config.replay_capacity);
    const std::vector<Transition>& transitions = stored.transitions;
    const long long n = stored.stored;
    const bool dropped = n > agent_config.replay_capacity;  // the oldest did not fit
    const torch::Tensor recent_r = checkpointTensor(stats, "recent_rewards", checkpoint_path, torch::kFloat64);
    const torch::Tensor recent_s = checkpointTensor(stats, "recent_steps", checkpoint_path, torch::kFloat64);
    if (recent_r.numel() != recent_s.numel())
      throw CheckpointError(checkpoint_path + ": the rolling statistics differ in length");

    // Commit.
    agent = std::move(loaded);
    progress = state;
    resumed = true;
    std::error_code ec;
    if (std::filesystem::equivalent(checkpoint_path, run_dir.path("latest.pt"), ec))
      latest_episode = state.episode;
    env_rng = env_gen;
    explore_rng = explore_gen;
    replay_rng = replay_gen;
    setTorchGeneratorState(torch_state);
    // The ring's slot layout too (checkpoints before it was stored: oldest first), when it fits this ring.
    const long long replay_next = state.replay_next_slot;
    if (replay_next >= 0 && replay_next < agent_config.replay_capacity && !dropped &&
        (n == agent_config.replay_capacity || replay_next == n % agent_config.replay_capacity))
      memory.assign(transitions, static_cast<int>(replay_next));
    else
      memory.assign(transitions);
    recent_rewards.assign(recent_r.data_ptr<double>(), recent_r.data_ptr<double>() + recent_r.numel());
    recent_steps.assign(recent_s.data_ptr<double>(), recent_s.data_ptr<double>() + recent_s.numel());
    while (static_cast<int>(recent_rewards.size()) > training.rolling_window)
    {
      recent_rewards.pop_front();
      recent_steps.pop_front();
    }
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(checkpoint_path + ": the checkpoint cannot be read: " + e.what_without_backtrace());
  }
}

}  // namespace snake_ddqn
