// The trainer's whole state in a checkpoint: weights and Adam moments (DdqnAgent), the counters
// (TrainingState, section "meta"), the generators ("rng"), the replay memory ("replay") and the rolling
// statistics ("stats").
#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <vector>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/state_encoding.h"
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
  const int n = memory.size();
  torch::Tensor states = torch::empty({ n }, torch::kInt16);
  torch::Tensor actions = torch::empty({ n }, torch::kInt8);
  torch::Tensor rewards = torch::empty({ n }, torch::kFloat32);
  torch::Tensor flags = torch::empty({ n }, torch::kUInt8);
  torch::Tensor next = torch::empty({ n }, torch::kInt16);
  for (int i = 0; i < n; ++i)
  {
    const Transition& t = memory.oldest(i);
    states.data_ptr<int16_t>()[i] = t.state;
    actions.data_ptr<int8_t>()[i] = t.action;
    rewards.data_ptr<float>()[i] = t.reward;
    flags.data_ptr<uint8_t>()[i] = t.flags;
    next.data_ptr<int16_t>()[i] = t.next_state;
  }
  torch::serialize::OutputArchive replay;
  replay.write("state", states, true);
  replay.write("action", actions, true);
  replay.write("reward", rewards, true);
  replay.write("flags", flags, true);
  replay.write("next_state", next, true);
  archive.write("replay", replay);

  torch::serialize::OutputArchive stats;
  stats.write("recent_rewards", doubles(recent_rewards), true);
  stats.write("recent_steps", doubles(recent_steps), true);
  archive.write("stats", stats);

  writeCheckpointFile(file, agent->shape(), archive);
}

void Trainer::Impl::resume(const std::string& checkpoint_path)
{
  if (run_dir.isOpen())
    throw std::logic_error("Trainer::resume: call it before openOutputDir() or run()");
  torch::serialize::InputArchive archive;
  const NetworkShape stored = readCheckpointFile(checkpoint_path, archive);
  checkShape(checkpoint_path, stored, agent->shape());

  // Everything is read into temporaries first, so a bad file leaves the trainer unchanged.
  auto loaded = std::make_unique<DdqnAgent>(agent_config, agent->actions());
  loaded->load(archive, checkpoint_path);
  try
  {
    torch::serialize::InputArchive meta = checkpointSection(archive, "meta", checkpoint_path);
    torch::serialize::InputArchive rng = checkpointSection(archive, "rng", checkpoint_path);
    torch::serialize::InputArchive replay = checkpointSection(archive, "replay", checkpoint_path);
    torch::serialize::InputArchive stats = checkpointSection(archive, "stats", checkpoint_path);

    const TrainingState state = readTrainingState(meta, checkpoint_path);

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

    const torch::Tensor states = checkpointTensor(replay, "state", checkpoint_path, torch::kInt16);
    const torch::Tensor actions = checkpointTensor(replay, "action", checkpoint_path, torch::kInt8);
    const torch::Tensor rewards = checkpointTensor(replay, "reward", checkpoint_path, torch::kFloat32);
    const torch::Tensor flags = checkpointTensor(replay, "flags", checkpoint_path, torch::kUInt8);
    const torch::Tensor next = checkpointTensor(replay, "next_state", checkpoint_path, torch::kInt16);
    const int64_t n = states.numel();
    if (actions.numel() != n || rewards.numel() != n || flags.numel() != n || next.numel() != n)
      throw CheckpointError(checkpoint_path + ": the replay memory columns differ in length");
    // A smaller configured capacity keeps the newest transitions.
    const int64_t first = std::max<int64_t>(0, n - agent_config.replay_capacity);
    std::vector<Transition> transitions;
    transitions.reserve(static_cast<std::size_t>(n - first));
    for (int64_t i = first; i < n; ++i)
    {
      Transition t;
      t.state = states.data_ptr<int16_t>()[i];
      t.action = actions.data_ptr<int8_t>()[i];
      t.reward = rewards.data_ptr<float>()[i];
      t.flags = flags.data_ptr<uint8_t>()[i];
      t.next_state = next.data_ptr<int16_t>()[i];
      if (t.state < 0 || t.state >= kStateBins || t.next_state < 0 || t.next_state >= kStateBins || t.action < 0 ||
          t.action >= loaded->actions())
        throw CheckpointError(checkpoint_path + ": the replay memory holds an invalid transition");
      transitions.push_back(t);
    }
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
    if (replay_next >= 0 && replay_next < agent_config.replay_capacity && first == 0 &&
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
