// Policy files: a training checkpoint's greedy policy without its training state (the format: checkpoint.h),
// written by snake_export_policy and loaded by GreedyPolicy::load like a checkpoint. Torch-free header;
// link snake_ddqn_agent.
#ifndef SNAKE_DDQN_AGENT_POLICY_FILE_H
#define SNAKE_DDQN_AGENT_POLICY_FILE_H

#include <string>
#include <vector>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace snake_ddqn
{
/// What an export is made of.
struct PolicyExport
{
  std::string checkpoint;  ///< the training checkpoint to export (a run's best.pt or latest.pt)
  std::string output;      ///< the policy file to write (atomically)
  /// RunConfig::effective() of the training as YAML text. Its agent and training sections are replaced by the
  /// checkpoint's own (TrainingState::config_yaml, in effect when it was written).
  std::string run_config_yaml;
  /// ObservationEncoder::name() of the run config's task; "" = not checked. The checkpoint's must equal it.
  std::string observation;
  std::string physics_model;  ///< PolicyRecord::physics_model (physicsModelName)
  std::string note;           ///< PolicyRecord::note
  std::string exported_utc;   ///< "" = now
};

/// Writes the policy file of `e.checkpoint` to `e.output`: its meta (replay_size 0: no replay memory is
/// stored), its online network and the "policy" section; returns the written file's readCheckpointInfo.
/// Throws CheckpointError for a checkpoint that cannot be read, is itself a policy file, or was trained on
/// another observation than `e.observation`; ConfigError for run_config_yaml that is not a YAML mapping.
CheckpointInfo exportPolicy(const PolicyExport& e);

/// PolicyRecord::physics_model of a run: the name of a model in <config_dir>/models/, the model file, or
/// "default" when none was selected.
std::string physicsModelName(const RunConfig& run);

/// Where the physics of `run` (its sections snake and gaits) differs from the training of the policy file
/// `info`: one "snake.physics.time_step: 0.0041666666666666666 at training, 0.0083333333333333332 now" per
/// setting (numbers compared as numbers). Empty when they agree, and for a training checkpoint (it records no
/// physics). Settings only one side knows are skipped.
std::vector<std::string> physicsDifferences(const CheckpointInfo& info, const RunConfig& run);

/// Throws CheckpointError naming `path` unless the policy was trained with the sensing `now`
/// (Environment::sensingRecord, e.g. the camera and detector of goal_sensing camera): the message lists the
/// differing settings, e.g. "camera.horizontal_fov: 100 at training, 90 now". A checkpoint that predates the
/// record (`trained` "") passes: it loads as the run's, as before.
void checkSensing(const std::string& path, const std::string& trained, const std::string& now);

/// "" when physicsDifferences is empty, else one warning naming the file, the physics model it was trained
/// with, the first differing settings and the fix (model:= / --model).
std::string physicsMismatchWarning(const CheckpointInfo& info, const RunConfig& run);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_POLICY_FILE_H
