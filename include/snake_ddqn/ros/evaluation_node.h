// evaluate_node: wires the core's Evaluator to ROS (parameters in; one evaluation/episode per episode, the
// snake display and CSV files out; with the planner the map and the plan after each action).
#ifndef SNAKE_DDQN_ROS_EVALUATION_NODE_H
#define SNAKE_DDQN_ROS_EVALUATION_NODE_H

#include <ros/ros.h>

#include <array>
#include <memory>
#include <vector>

#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/ros/navigation_messages.h"
#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/run_control.h"
#include "snake_ddqn/ros/snake_display.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace snake_ddqn
{
/// Runs ~episodes of ~policy on ~terrain and reports each episode (evaluation/episode) and the Table II
/// summary (evaluation/summary, latched, and the CSV files); serves ~pause. With the run's navigation.enabled,
/// snake/map and snake/plan (NavigationPublisher) in world_frame after every action.
class EvaluationNode
{
public:
  /// Builds the task and the policy (loading the checkpoint) and only then advertises. Throws ConfigError
  /// (including CheckpointError) before advertising anything.
  EvaluationNode(const ros::NodeHandle& nh, const EvaluateNodeParams& params);
  ~EvaluationNode();
  EvaluationNode(const EvaluationNode&) = delete;
  EvaluationNode& operator=(const EvaluationNode&) = delete;

  /// Runs the episodes (stopping when `should_stop` says so, pausing on ~pause), writes
  /// <output_dir>/<terrain>_{episodes,summary}.csv, publishes evaluation/summary and returns the summary.
  EvaluationSummary run(const std::function<bool()>& should_stop);
  /// "<terrain>": the stem of the CSV files (the policy is in their rows and, by convention, in output_dir).
  std::string csvStem() const;
  const std::string& policyName() const { return params_.policy; }

private:
  void publishEpisode(const EpisodeOutcome& outcome);
  void publishSummary(const EvaluationSummary& summary);
  /// With the planner, after an action: snake/map and snake/plan.
  void publishNavigation();

  ros::NodeHandle nh_;
  EvaluateNodeParams params_;
  std::unique_ptr<SnakeTask> task_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<SnakeDisplay> display_;
  std::unique_ptr<NavigationPublisher> navigation_;  ///< with the planner
  std::array<double, 3> published_action_{};  ///< (sim time [s], goal x, y [m]) of the last map published
  ros::Publisher episode_pub_;
  ros::Publisher summary_pub_;
  std::unique_ptr<RunControl> control_;
};

/// The whole of evaluate_node's main after ros::init (with NoSigintHandler); returns the exit code of
/// common/exit_codes.h (see runNode).
int runEvaluateNode();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_EVALUATION_NODE_H
