// The policy of a node's ~policy parameter.
#include "snake_ddqn/ros/node_policy.h"

#include <ros/ros.h>

#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/policy_file.h"

namespace snake_ddqn
{
std::unique_ptr<Policy> loadNodePolicy(const std::string& policy, const std::string& checkpoint,
                                       double heuristic_threshold_deg,
                                       std::shared_ptr<const ObservationEncoder> encoder, int action_count,
                                       const std::string& sensing_record, const RunConfig& run)
{
  if (policy != "checkpoint")
    return makeBaselinePolicy(policy, action_count, heuristic_threshold_deg, run.task.goal_sensing);
  std::unique_ptr<GreedyPolicy> greedy;
  try
  {
    // The load checks that the network's input is the task's encoded observation and its outputs the gaits.
    greedy = std::make_unique<GreedyPolicy>(loadGreedyPolicy(checkpoint, std::move(encoder), action_count, sensing_record));
  }
  catch (const ConfigError& e)
  {
    throw ConfigError("rosparam " + ros::names::resolve("~checkpoint") + ": " + e.what());
  }
  const CheckpointInfo& info = greedy->info();
  ROS_INFO("%s %s: %s, written after %d episodes / %lld steps, best episode reward %.2f",
           info.kind == CheckpointKind::POLICY ? "policy file" : "checkpoint", info.path.c_str(),
           info.shape.describe().c_str(), info.episode, info.total_steps, info.best_reward);
  if (info.kind == CheckpointKind::POLICY)
    ROS_INFO("policy file %s: physics model %s, exported %s from %s (%s)", info.path.c_str(),
             info.policy.physics_model.c_str(), info.policy.exported_utc.c_str(),
             info.policy.source_checkpoint.c_str(), info.policy.note.c_str());
  const std::string warning = physicsMismatchWarning(info, run);
  if (!warning.empty())
    ROS_WARN("%s", warning.c_str());
  return greedy;
}
}  // namespace snake_ddqn
