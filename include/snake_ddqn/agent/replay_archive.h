// The replay memory in a checkpoint: compact columns of observation codes, actions, rewards and flags.
// Includes torch: only for src/agent/*.cpp and tests.
#ifndef SNAKE_DDQN_AGENT_REPLAY_ARCHIVE_H
#define SNAKE_DDQN_AGENT_REPLAY_ARCHIVE_H

#include <torch/torch.h>

#include <string>
#include <vector>

#include "snake_ddqn/rl/task/observation.h"
#include "snake_ddqn/rl/training/replay_memory.h"

namespace snake_ddqn
{
/// Writes the transitions of `memory`, oldest first: "state" and "next_state" int16 [n * codes] (observation
/// i's codes at i * codes), "action" int8, "reward" float32, "flags" uint8 [n], and "codes" (an int) when
/// an observation has more than one code. With one code this is the layout of every earlier checkpoint.
void writeReplay(const ReplayMemory& memory, torch::serialize::OutputArchive& replay);

/// What readReplay found.
struct StoredReplay
{
  long long stored = 0;                  ///< transitions in the file
  std::vector<Transition> transitions;  ///< the newest `capacity` of them, oldest first
};

/// Reads what writeReplay wrote, keeping the newest `capacity` transitions. Throws CheckpointError naming
/// `path` for missing or mismatched columns, another number of codes than `encoder`'s, or a transition
/// whose observation `encoder` rejects or whose action is outside 0..actions-1.
StoredReplay readReplay(torch::serialize::InputArchive& replay, const std::string& path,
                        const ObservationEncoder& encoder, int actions, int capacity);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_REPLAY_ARCHIVE_H
