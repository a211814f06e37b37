// Runs Double-DQN training episodes on an Environment, reports every step and episode, writes checkpoints and
// CSV logs. Torch-free header (pimpl): the ROS training node includes it; link snake_ddqn_agent.
#ifndef SNAKE_DDQN_AGENT_TRAINER_H
#define SNAKE_DDQN_AGENT_TRAINER_H

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_ddqn/agent/stepper.h"
#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/rl/task/environment.h"
#include "snake_ddqn/rl/training/run_directory.h"
#include "snake_ddqn/rl/training/training_log.h"

namespace snake_ddqn
{
/// Learning produced a NaN or infinite loss, weight or Adam moment. Trainer::run stops at once and writes no
/// checkpoint of that state, so latest.pt and best.pt stay the last good ones; the message names the step,
/// the episode and those checkpoints.
class TrainingDivergedError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Why Trainer::run returned.
enum class StopReason : int
{
  EPISODES = 0,  ///< TrainingConfig::episodes reached
  STEPS = 1,     ///< TrainingConfig::max_total_steps reached
  REQUESTED = 2  ///< should_stop returned true
};

/// Trains the Double-DQN agent on an environment. Sets up torch threads (once per process), seeds every
/// generator from TrainingConfig::seed, owns the agent, replay memory and run directory:
///   <output_dir>/best.pt       whenever an episode's reward is the highest so far (the paper's selection), or
///                              with TrainingConfig::model_selection VALIDATION whenever a validation's mean
///                              reward is
///   <output_dir>/validation.csv  one ValidationRecord per row (model_selection VALIDATION)
///   <output_dir>/latest.pt     every checkpoint_every episodes and when run() returns
///   <output_dir>/episodes.csv  one EpisodeRecord per row
///   <output_dir>/steps.csv     one StepRecord per row (if TrainingConfig::step_log)
///   <output_dir>/.lock         held (flock) while a trainer uses the directory
/// After each episode its CSV rows are flushed first, then best.pt and latest.pt are written, so a process
/// killed at any moment leaves CSV files that hold at least the episodes of latest.pt; resuming drops the
/// rows written after the checkpoint (those episodes are run again, the same way with one thread).
/// The environment must outlive the trainer; its encoder() gives the network's input and its
/// actionCount() the network's outputs. Model selection by validation runs its greedy episodes on a second
/// environment (the same task, so the training environment's episodes are untouched).
///
/// Per environment step: epsilon = schedule(steps taken so far); epsilon-greedy action; env.step; the
/// transition (s, a, r, s', terminated, truncated) is stored (not when the simulation failed: its s' is
/// meaningless; a non-finite reward counts as a failure); once the memory holds min_replay_size transitions,
/// gradient_steps_per_env_step updates on uniform batches (a NaN or infinite loss stops learning:
/// TrainingDivergedError). An episode ends terminated, failed, or truncated at max_episode_steps (also when
/// max_total_steps is reached). After each episode: every target_update_episodes episodes the target net is
/// copied from the online net; a validation (model_selection VALIDATION) every validation_every episodes and
/// after the last; best.pt if the reward (or the validation's) is the highest so far; latest.pt every
/// checkpoint_every episodes. Choices where the paper is silent: epsilon decays from the first step (also
/// during the replay warm-up); batches are drawn without replacement; the loss is the mean over the batch
/// of the squared TD error of the taken action; weights start Glorot-uniform with zero biases (Keras).
/// One thread (TrainingConfig::threads = 1) and one seed reproduce a run exactly.
///
/// How the steps are taken is the Stepper's (stepper.h): with TrainingConfig::overlap_physics and an
/// environment with deterministicReplay() the next step's physics overlaps this step's gradient steps, with
/// the same records, weights and checkpoints bit for bit; only wall time changes.
class Trainer
{
public:
  /// Throws ConfigError on an invalid config or an environment that does not match the network, and with
  /// training.model_selection VALIDATION when `validation_env` is null, is `env` or differs from it in
  /// observation or actions (it must outlive the trainer; ignored with the paper's selection).
  Trainer(const AgentConfig& agent, const TrainingConfig& training, Environment& env,
          Environment* validation_env = nullptr);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  /// Called after every environment step (from the thread that calls run()). The environment may already
  /// have taken the next step (overlapped physics): read the record, not the environment.
  void setStepCallback(std::function<void(const StepRecord&)> callback);
  /// Called after every finished episode (after its checkpoints were written).
  void setEpisodeCallback(std::function<void(const EpisodeRecord&)> callback);
  /// Called after every validation (model_selection VALIDATION), before the episode callback of its episode.
  void setValidationCallback(std::function<void(const ValidationRecord&)> callback);

  /// Continues a run from a checkpoint written by saveCheckpoint (usually <run>/latest.pt): weights,
  /// optimizer, counters, epsilon, RNG states, replay memory, best reward and failure count. The checkpoint's
  /// network shape and action count must match this trainer's; otherwise (or for a corrupt or truncated
  /// file) a CheckpointError is thrown and the trainer is unchanged. CSV logs are appended to, after
  /// openOutputDir dropped their rows beyond the checkpoint. The TrainingConfig given to the constructor
  /// (episodes, output_dir...) stays in effect, so a run can be extended. Call before openOutputDir or run
  /// (std::logic_error after).
  void resume(const std::string& checkpoint_path);

  /// The run config in effect (RunConfig::describe()), which openOutputDir writes as run_config.yaml in the
  /// run directory (snake_export_policy stores it in a policy file). Call before openOutputDir or run.
  void setRunConfig(const std::string& run_config_yaml);

  /// Prepares the output directory, so that a bad one fails at start-up rather than hours later: creates it,
  /// locks it (a second trainer on the same directory is refused), refuses one that already holds a run
  /// (latest.pt, best.pt, episodes.csv or steps.csv) unless resume() was called, removes temporaries of a
  /// killed writer, writes and removes a probe checkpoint of full size (an unwritable directory or a full
  /// disk fails here), trims the CSV logs of a resumed run to its checkpoint and opens them. Throws
  /// ConfigError naming output_dir. run() calls it when it has not been called; later calls do nothing.
  /// Before the directory, a run not resumed loads TrainingConfig::init_weights when set: CheckpointError
  /// naming the file when it cannot be read or does not fit the network, observation or sensing.
  OutputDirReport openOutputDir();

  /// Runs episodes until TrainingConfig::episodes or max_total_steps is reached, or `should_stop` returns
  /// true (asked after every environment step; the current episode then ends as `interrupted`). Writes
  /// latest.pt before returning. Can be called again to continue (e.g. after raising the episode count).
  /// Throws TrainingDivergedError (without writing any checkpoint) when learning produces a NaN or infinite
  /// loss or weight, CheckpointError or std::runtime_error when a checkpoint or log cannot be written.
  StopReason run(const std::function<bool()>& should_stop = {});

  /// Writes a checkpoint of the whole training state atomically (temporary file in the same directory,
  /// flushed, then renamed over `path`). Throws CheckpointError if it cannot be written, and
  /// TrainingDivergedError (writing nothing) if a weight or Adam moment is NaN or infinite.
  void saveCheckpoint(const std::string& path) const;

  int episode() const;           ///< episodes finished
  long long totalSteps() const;  ///< environment steps taken
  double epsilon() const;        ///< exploration rate for the next step
  double bestReward() const;     ///< highest episode reward so far (-inf before the first episode)
  double bestValidationReward() const;  ///< highest mean reward of a validation so far (-inf before one)
  int failedEpisodes() const;    ///< episodes ended by a physics blow-up (or a non-finite reward), over resumes
  long long gradientSteps() const;  ///< gradient steps taken
  /// Environment work beyond the steps taken, in this process (all zero before run() and when sequential).
  const StepperStats& stepperStats() const;
  const std::string& outputDir() const;
  const AgentConfig& agentConfig() const;
  const TrainingConfig& trainingConfig() const;

  /// The greedy action of the online net for `observation` (no exploration, no side effects).
  int greedyAction(const Observation& observation) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_TRAINER_H
