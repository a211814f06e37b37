// The policy a node runs, by its ~policy parameter: a policy file or checkpoint (its load logged, a physics
// mismatch warned about) or a baseline. evaluate_node and snake_controller share it.
#ifndef SNAKE_DDQN_ROS_NODE_POLICY_H
#define SNAKE_DDQN_ROS_NODE_POLICY_H

#include <memory>
#include <string>

#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace snake_ddqn
{
/// `policy` checkpoint: GreedyPolicy of `checkpoint` for observations of `encoder`, `action_count` actions and
/// the sensing `sensing_record` (Environment::sensingRecord; a ConfigError naming ~checkpoint when it does not
/// fit); else makeBaselinePolicy(policy, ...) with the run's goal sensing.
std::unique_ptr<Policy> loadNodePolicy(const std::string& policy, const std::string& checkpoint,
                                       double heuristic_threshold_deg,
                                       std::shared_ptr<const ObservationEncoder> encoder, int action_count,
                                       const std::string& sensing_record, const RunConfig& run);
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_NODE_POLICY_H
