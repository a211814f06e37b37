// The checkpoint file format of the trainer, and its torch-free metadata (what a ROS node can show about a
// checkpoint before using it). Implemented in snake_ddqn_agent.
//
// A checkpoint file is a short text header followed by a payload written with torch's OutputArchive:
//   SNAKE_DDQN_CHECKPOINT <format version>
//   arch <rows> <bins> <conv_channels> <kernel_size> <stride> <hidden_units> <actions>
//   payload <bytes> fnv1a64 <16 hex digits>
//   <payload bytes>
// The header is checked (magic, version, size, checksum, architecture) before torch sees any byte, so a
// truncated, corrupt or mismatched file is a CheckpointError, never a libtorch crash or a silent reshape.
// The payload is a TorchScript archive: torch's loader would compile its code/ sources and run methods such
// as __setstate__ while unpickling, so any code beyond attribute declarations is refused before torch
// parses the archive (loading never runs code from the file). Weights holding NaN or Inf are refused too.
#ifndef SNAKE_DDQN_AGENT_CHECKPOINT_H
#define SNAKE_DDQN_AGENT_CHECKPOINT_H

#include <cstdint>
#include <string>

#include "snake_ddqn/agent/training_state.h"
#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
/// A checkpoint that cannot be read or written, or does not fit: the message names the file and the cause.
/// A ConfigError, so code that reports bad configuration reports this too.
class CheckpointError : public ConfigError
{
public:
  using ConfigError::ConfigError;
};

constexpr int kCheckpointFormatVersion = 1;

/// The network shape stored in the header: equal shapes are required to load weights.
struct NetworkShape
{
  int rows = 6;
  int bins = 121;
  int conv_channels = 32;
  int kernel_size = 2;
  int stride = 2;
  int hidden_units = 64;
  int actions = 3;

  bool operator==(const NetworkShape& other) const;
  bool operator!=(const NetworkShape& other) const { return !(*this == other); }
  /// e.g. "input 1@6x121, conv 32 k2 s2 -> 32@3x60 (flatten 5760), fc 64, 3 actions"
  std::string describe() const;
  /// Flattened conv output size (5760 for the paper's network).
  int flattenSize() const;
};

/// NetworkShape of a config for an environment with `actions` actions and an input of rows x columns
/// (ObservationEncoder::rows(), columns(); by default the paper's 6 x 121).
NetworkShape networkShapeOf(const NetworkConfig& network, int actions, int rows = kStateRows,
                            int columns = kStateBins);

/// What a checkpoint says about the run that wrote it: the file, its network and the run's TrainingState
/// (episode, total_steps, epsilon, best_reward, replay_size, config_yaml...).
struct CheckpointInfo : TrainingState
{
  std::string path;
  int format_version = 0;
  NetworkShape shape;
};

/// Reads and verifies a checkpoint (header, checksum, payload) and returns its metadata.
/// Throws CheckpointError for a missing, truncated, corrupt or unknown-version file.
CheckpointInfo readCheckpointInfo(const std::string& path);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_CHECKPOINT_H
