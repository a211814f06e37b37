// train_node: wires the core's Double-DQN Trainer to ROS (parameters in; progress, pose and markers out).
#ifndef SNAKE_DDQN_ROS_TRAINING_NODE_H
#define SNAKE_DDQN_ROS_TRAINING_NODE_H

#include <ros/ros.h>

#include <memory>

#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/run_control.h"
#include "snake_ddqn/ros/snake_display.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/agent/trainer.h"

namespace snake_ddqn
{
/// Trains on ~terrain and publishes training/progress once per episode plus the SnakeDisplay topics; serves
/// ~pause and ~save_checkpoint (latest.pt now, through Trainer::saveCheckpoint).
class TrainingNode
{
public:
  /// Builds the task and the trainer from validated parameters (resuming if asked), prepares the output
  /// directory (Trainer::openOutputDir: refused if it holds a run and ~resume is false, locked, probe-written)
  /// and only then advertises its topics. Throws ConfigError (including CheckpointError) before advertising
  /// anything.
  TrainingNode(const ros::NodeHandle& nh, const TrainNodeParams& params);
  ~TrainingNode();
  TrainingNode(const TrainingNode&) = delete;
  TrainingNode& operator=(const TrainingNode&) = delete;

  /// Trains until the configured episodes or steps are done or `should_stop` returns true (checked after
  /// every environment step, where ~pause and ~save_checkpoint requests are carried out too); the trainer
  /// writes latest.pt before this returns.
  StopReason run(const std::function<bool()>& should_stop);
  const Trainer& trainer() const { return *trainer_; }

private:
  void publishProgress(const EpisodeRecord& record);

  ros::NodeHandle nh_;
  TrainNodeParams params_;
  std::unique_ptr<SnakeTask> task_;
  std::unique_ptr<SnakeTask> validation_task_;  ///< with model_selection validation (not displayed)
  std::unique_ptr<Trainer> trainer_;
  std::unique_ptr<SnakeDisplay> display_;
  ros::Publisher progress_pub_;
  std::unique_ptr<RunControl> control_;
};

/// The whole of train_node's main after ros::init (with NoSigintHandler): reads ~ parameters, logs them,
/// trains; returns the exit code of common/exit_codes.h (see runNode).
int runTrainNode();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_TRAINING_NODE_H
