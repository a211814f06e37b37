// The learned greedy policy, loaded from a policy file or a training checkpoint, as a Policy the Evaluator
// runs. Torch-free header: the ROS evaluation node includes it; link snake_ddqn_agent.
#ifndef SNAKE_DDQN_AGENT_GREEDY_POLICY_H
#define SNAKE_DDQN_AGENT_GREEDY_POLICY_H

#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/observation.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
/// argmax_a Q(s, a) of the online network of a policy file (models/*.pt) or a training checkpoint, or of the
/// mean Q of an ensemble of such networks (loadEnsemble: several trainings' policies voting by mean Q). With a
/// row-replicated encoder (the paper's task: 121 beta bins) load() evaluates the network once for every code
/// and act() is a table lookup (no torch, thread-safe); otherwise act() encodes the observation and evaluates
/// the network.
class GreedyPolicy : public Policy
{
public:
  /// Loads the online network of a policy file (snake_export_policy) or a training checkpoint (best.pt or
  /// latest.pt) for observations of `encoder`; info().kind says which. Throws
  /// CheckpointError for a missing, corrupt or truncated file, or one whose network input is not the
  /// encoder's rows x columns.
  static GreedyPolicy load(const std::string& checkpoint_path,
                           std::shared_ptr<const ObservationEncoder> encoder = betaBinEncoder());
  /// An ensemble: Q(s, a) is the mean of the members' online networks (loaded and checked as load() does),
  /// summed in the order given; one member is load(). Also throws CheckpointError naming the member when its
  /// number of actions or its sensing record differs from the first member's.
  static GreedyPolicy loadEnsemble(const std::vector<std::string>& checkpoint_paths,
                                   std::shared_ptr<const ObservationEncoder> encoder);

  GreedyPolicy(GreedyPolicy&&) noexcept;
  GreedyPolicy& operator=(GreedyPolicy&&) noexcept;
  ~GreedyPolicy() override;

  /// Greedy action for an observation (ties: the lowest action index). Throws std::out_of_range for an
  /// observation the encoder does not accept.
  int act(const Observation& observation) const;
  /// Q(s, a) for every action of an observation.
  std::vector<double> qValues(const Observation& observation) const;
  int selectAction(const Observation& observation, const EnvironmentInfo& /*info*/) override
  {
    return act(observation);
  }
  std::string name() const override { return "checkpoint"; }
  const ObservationEncoder& encoder() const;
  int actionCount() const;
  /// The first member's checkpoint (the only one unless an ensemble).
  const CheckpointInfo& info() const;
  /// Every member's checkpoint, in the order given (one unless an ensemble; the first is info()).
  const std::vector<CheckpointInfo>& members() const;

private:
  GreedyPolicy();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// GreedyPolicy::load of a policy that must choose among `action_count` actions and see through the sensing
/// `sensing_record` (the task's Environment::sensingRecord): also throws CheckpointError naming the checkpoint
/// when its network has another number of outputs, or it was trained with another camera or detector
/// (checkSensing).
GreedyPolicy loadGreedyPolicy(const std::string& checkpoint_path, std::shared_ptr<const ObservationEncoder> encoder,
                              int action_count, const std::string& sensing_record);
/// loadGreedyPolicy of an ensemble (GreedyPolicy::loadEnsemble); every member must pass the same checks.
GreedyPolicy loadGreedyPolicy(const std::vector<std::string>& checkpoint_paths,
                              std::shared_ptr<const ObservationEncoder> encoder, int action_count,
                              const std::string& sensing_record);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_GREEDY_POLICY_H
