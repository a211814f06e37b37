#include "snake_ddqn/agent/replay_archive.h"

#include <algorithm>

#include "snake_ddqn/agent/checkpoint_io.h"

namespace snake_ddqn
{
void writeReplay(const ReplayMemory& memory, torch::serialize::OutputArchive& replay)
{
  const int n = memory.size();
  const int codes = memory.codesPerObservation();
  torch::Tensor states = torch::empty({ static_cast<int64_t>(n) * codes }, torch::kInt16);
  torch::Tensor actions = torch::empty({ n }, torch::kInt8);
  torch::Tensor rewards = torch::empty({ n }, torch::kFloat32);
  torch::Tensor flags = torch::empty({ n }, torch::kUInt8);
  torch::Tensor next = torch::empty({ static_cast<int64_t>(n) * codes }, torch::kInt16);
  for (int i = 0; i < n; ++i)
  {
    const int slot = memory.oldestSlot(i);
    std::copy_n(memory.stateCodes(slot), codes, states.data_ptr<int16_t>() + static_cast<std::size_t>(i) * codes);
    actions.data_ptr<int8_t>()[i] = static_cast<int8_t>(memory.action(slot));
    rewards.data_ptr<float>()[i] = memory.reward(slot);
    flags.data_ptr<uint8_t>()[i] = memory.flags(slot);
    std::copy_n(memory.nextStateCodes(slot), codes, next.data_ptr<int16_t>() + static_cast<std::size_t>(i) * codes);
  }
  replay.write("state", states, true);
  replay.write("action", actions, true);
  replay.write("reward", rewards, true);
  replay.write("flags", flags, true);
  replay.write("next_state", next, true);
  if (codes != 1)
    replay.write("codes", c10::IValue(static_cast<int64_t>(codes)));
}

StoredReplay readReplay(torch::serialize::InputArchive& replay, const std::string& path,
                        const ObservationEncoder& encoder, int actions, int capacity)
{
  c10::IValue codes_value;  // absent: one code per observation
  const long long codes = replay.try_read("codes", codes_value) && codes_value.isInt() ? codes_value.toInt() : 1;
  if (codes != encoder.codeCount())
    throw CheckpointError(path + ": the replay memory stores " + std::to_string(codes) +
                          " codes per observation: expected " + std::to_string(encoder.codeCount()));
  const torch::Tensor states = checkpointTensor(replay, "state", path, torch::kInt16);
  const torch::Tensor action = checkpointTensor(replay, "action", path, torch::kInt8);
  const torch::Tensor rewards = checkpointTensor(replay, "reward", path, torch::kFloat32);
  const torch::Tensor flags = checkpointTensor(replay, "flags", path, torch::kUInt8);
  const torch::Tensor next = checkpointTensor(replay, "next_state", path, torch::kInt16);
  const int64_t n = action.numel();
  if (states.numel() != n * codes || rewards.numel() != n || flags.numel() != n || next.numel() != n * codes)
    throw CheckpointError(path + ": the replay memory columns differ in length");
  StoredReplay out;
  out.stored = n;
  // A smaller configured capacity keeps the newest transitions.
  const int64_t first = std::max<int64_t>(0, n - capacity);
  out.transitions.reserve(static_cast<std::size_t>(n - first));
  const int c = static_cast<int>(codes);
  for (int64_t i = first; i < n; ++i)
  {
    Transition t;
    t.state = Observation(states.data_ptr<int16_t>() + i * c, c);
    t.action = action.data_ptr<int8_t>()[i];
    t.reward = rewards.data_ptr<float>()[i];
    t.flags = flags.data_ptr<uint8_t>()[i];
    t.next_state = Observation(next.data_ptr<int16_t>() + i * c, c);
    if (!encoder.valid(t.state) || !encoder.valid(t.next_state) || t.action < 0 || t.action >= actions)
      throw CheckpointError(path + ": the replay memory holds an invalid transition");
    out.transitions.push_back(std::move(t));
  }
  return out;
}

}  // namespace snake_ddqn
