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
//
// A policy file (snake_export_policy, policy_file.h) is the same container with the magic SNAKE_DDQN_POLICY:
// what a greedy policy needs to act and nothing a training resumes from. Its payload holds
//   meta    the TrainingState of the checkpoint it was exported from (episode, observation, sensing, config_yaml...)
//   online  the online network's weights (no target network, no Adam moments, no replay memory, no generators)
//   policy  texts: observation, physics_model, run_config_yaml (RunConfig::effective() of the training),
//           source_checkpoint, source_fnv1a64, source_episode, exported_utc, note, settings_yaml (empty: room for
//           the camera and planner settings a policy will need)
// readCheckpointInfo and GreedyPolicy::load read both kinds; Trainer::resume refuses a policy file.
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

/// Which container a file is: a training's full checkpoint (best.pt, latest.pt) or an exported policy file.
enum class CheckpointKind
{
  TRAINING,  ///< magic SNAKE_DDQN_CHECKPOINT: everything Trainer::resume needs
  POLICY     ///< magic SNAKE_DDQN_POLICY: the weights and what the policy needs to act
};

/// The "policy" section of a policy file: what the policy was trained with and where it comes from.
struct PolicyRecord
{
  std::string observation;      ///< ObservationEncoder::name() trained on (equals TrainingState::observation)
  /// The physics model of the training: a name of config/models/ ("box_240hz"), a model file, or "default"
  /// (the config directory's snake.yaml and gaits.yaml; box_120hz in the package's config).
  std::string physics_model;
  std::string run_config_yaml;  ///< RunConfig::effective() of the training as YAML text
  std::string source_checkpoint;  ///< file name of the checkpoint it was exported from, e.g. "best.pt"
  std::string source_fnv1a64;   ///< 16 hex digits: FNV-1a of that whole file
  int source_episode = 0;       ///< episodes the training had finished when the source checkpoint was written
  std::string exported_utc;     ///< time of the export, e.g. "2026-12-21T20:00:00Z"
  std::string note;             ///< free text of the export, e.g. "run.sh at 4fd832c, seed 1"
  /// Settings the policy needs beyond the run config, as YAML ("" so far): room for camera and planner
  /// settings.
  std::string settings_yaml;
};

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
  CheckpointKind kind = CheckpointKind::TRAINING;
  PolicyRecord policy;  ///< a policy file's "policy" section; empty for a training checkpoint
};

/// Reads and verifies a checkpoint or a policy file (header, checksum, payload) and returns its metadata.
/// Throws CheckpointError for a missing, truncated, corrupt or unknown-version file.
CheckpointInfo readCheckpointInfo(const std::string& path);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_CHECKPOINT_H
