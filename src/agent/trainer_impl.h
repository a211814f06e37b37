// The trainer's state, shared by trainer.cpp (the episode loop) and trainer_checkpoint.cpp (save, resume).
// Private to src/agent.
#ifndef SNAKE_DDQN_AGENT_TRAINER_IMPL_H
#define SNAKE_DDQN_AGENT_TRAINER_IMPL_H

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/agent/stepper.h"
#include "snake_ddqn/agent/trainer.h"
#include "snake_ddqn/agent/training_state.h"
#include "snake_ddqn/rl/training/epsilon_schedule.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/training/replay_memory.h"
#include "snake_ddqn/rl/training/run_directory.h"

namespace snake_ddqn
{
struct Trainer::Impl
{
  Impl(const AgentConfig& a, const TrainingConfig& t, Environment& e, Environment* v)
    : agent_config(a)
    , training(t)
    , env(e)
    , validation_env(v)
    , schedule(a.epsilon_initial, a.epsilon_final, a.epsilon_decay_steps, a.epsilon_update_every)
    , memory(a.replay_capacity, e.encoder()->codeCount())
    , run_dir(t.output_dir)
  {
  }

  AgentConfig agent_config;
  TrainingConfig training;
  Environment& env;
  Environment* validation_env;  ///< with model_selection VALIDATION, else null
  EpsilonSchedule schedule;
  ReplayMemory memory;
  std::unique_ptr<DdqnAgent> agent;
  std::unique_ptr<Policy> demonstrator;  ///< acts the first demonstration_episodes episodes; null without them
  std::mt19937_64 env_rng, explore_rng, replay_rng;
  /// Counters and statistics; its epsilon, replay and config fields are filled when a checkpoint is written.
  TrainingState progress;
  std::deque<double> recent_rewards, recent_steps;  ///< of the last rolling_window episodes

  bool resumed = false;
  bool diverged = false;
  int latest_episode = -1;  ///< episode of the latest.pt on disk (written or resumed from); -1 none
  int best_episode = -1;    ///< episode of the best.pt written by this process; -1 none
  RunDirectory run_dir;
  std::string run_config_yaml;  ///< setRunConfig: written as run_config.yaml by openOutputDir
  std::unique_ptr<Stepper> stepper;  ///< created by run(), once the agent is final

  std::function<void(const StepRecord&)> step_callback;
  std::function<void(const EpisodeRecord&)> episode_callback;
  std::function<void(const ValidationRecord&)> validation_callback;

  double epsilonNow() const { return schedule.value(progress.total_steps); }
  /// Whether episode `episode` (1-based) is acted by the demonstrator.
  bool demonstrates(int episode) const { return episode <= training.demonstration_episodes; }

  /// Both nets <- the online net of `path` (training.init_weights), after checking its network shape,
  /// observation and sensing; CheckpointError naming `path` leaves the agent unchanged.
  void initWeights(const std::string& path);
  /// The run directory, opened once (resume() before it).
  OutputDirReport openOutputDir();
  /// Runs one episode; returns true when it was cut short by should_stop.
  bool runEpisode(const std::function<bool()>& should_stop);
  /// gradient_steps_per_env_step updates once the memory holds min_replay_size transitions; the last loss,
  /// NaN when none ran (warm-up).
  double learn();
  /// After an episode: counters, target sync, rolling means, the logs, best.pt and latest.pt, the callback.
  void endEpisode(EpisodeRecord& rec, std::chrono::steady_clock::time_point wall_start);
  /// Whether the episode just finished is followed by a validation (model_selection VALIDATION).
  bool validatesAfter(const EpisodeRecord& rec) const;
  /// Greedy episodes of the online net on validation_env; updates the best validation reward.
  ValidationRecord validate();
  /// Stops learning: throws TrainingDivergedError naming the step and the checkpoints kept.
  [[noreturn]] void diverge(const std::string& what);

  /// Writes the whole training state to `file` (trainer_checkpoint.cpp).
  void save(const std::string& file);
  /// Reads it back from `file`; leaves everything unchanged when the file is bad (trainer_checkpoint.cpp).
  void resume(const std::string& file);
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_TRAINER_IMPL_H
