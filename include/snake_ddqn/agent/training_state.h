// The counters and statistics of a training run, as the "meta" section of a checkpoint holds them: the one
// list of those keys, used by the trainer's save and resume and by readCheckpointInfo. Torch-free header.
#ifndef SNAKE_DDQN_AGENT_TRAINING_STATE_H
#define SNAKE_DDQN_AGENT_TRAINING_STATE_H

#include <limits>
#include <string>

namespace torch
{
namespace serialize
{
class InputArchive;
class OutputArchive;
}  // namespace serialize
}  // namespace torch

namespace snake_ddqn
{
/// Where a run stands. Written at every checkpoint; weights, generators and the replay memory are stored
/// beside it.
struct TrainingState
{
  int episode = 0;                ///< episodes finished
  long long total_steps = 0;      ///< environment steps taken
  long long gradient_steps = 0;   ///< gradient steps taken
  double epsilon = 0.0;           ///< exploration rate for the next step
  double best_reward = -std::numeric_limits<double>::infinity();  ///< highest episode reward so far
  double last_episode_reward = 0.0;  ///< reward of the last finished episode
  double total_wall_time = 0.0;   ///< wall-clock time of training so far, over resumes [s]
  double total_sim_time = 0.0;    ///< simulated time of training so far, over resumes [s]
  int replay_size = 0;            ///< transitions in the stored replay memory
  int failed_episodes = 0;        ///< episodes ended by a physics blow-up (0 in checkpoints that predate it)
  long long replay_next_slot = -1;  ///< the ring's next slot; -1 in checkpoints that predate it
  std::string config_yaml;        ///< the agent: and training: sections in effect (ddqnConfigToYaml)
  /// ObservationEncoder::name() of the environment trained on; "paper" in checkpoints that predate it.
  std::string observation = "paper";
  /// Highest mean reward of a validation so far (TrainingConfig::model_selection VALIDATION); -inf before
  /// the first one and in checkpoints that predate it.
  double best_validation_reward = -std::numeric_limits<double>::infinity();
  int best_validation_episode = 0;  ///< the episode after which it was measured (best.pt); 0 none
  /// Environment::sensingRecord() of the environment trained on (the camera and the detector of goal_sensing
  /// camera); "" in checkpoints that predate it, which load as the run's.
  std::string sensing;
};

/// Writes every key of `state` into `meta`.
void writeTrainingState(const TrainingState& state, torch::serialize::OutputArchive& meta);

/// Reads `meta` of checkpoint `path`. Throws CheckpointError naming the file when a key is missing or of
/// another type (failed_episodes, replay_next_slot, observation and the best validation may be absent) or the counters are invalid.
TrainingState readTrainingState(torch::serialize::InputArchive& meta, const std::string& path);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_TRAINING_STATE_H
