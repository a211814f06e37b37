// The Double-DQN learner: online and target Q-networks, Adam, epsilon-greedy acting, the TD update on replay
// batches. Includes torch: only for src/agent/*.cpp and tests.
#ifndef SNAKE_DDQN_AGENT_DDQN_AGENT_H
#define SNAKE_DDQN_AGENT_DDQN_AGENT_H

#include <torch/torch.h>

#include <memory>
#include <random>
#include <vector>

#include "snake_ddqn/rl/agent_config.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/replay_memory.h"

namespace snake_ddqn
{
/// TD targets of a batch (no gradient). rewards [B], terminated [B] (1 = terminal, no bootstrap; a
/// time-limit truncation is not terminal), q_online_next = Q(s', .; w) [B, A], q_target_next =
/// Q(s', .; w_tar) [B, A]:
///   DOUBLE_DQN (Eq. 7): y = r + gamma (1 - terminated) Q(s', argmax_a Q(s', a; w); w_tar)
///   DQN (Eq. 6):        y = r + gamma (1 - terminated) max_a Q(s', a; w_tar)   (q_online_next unused)
torch::Tensor tdTargets(TargetType type, double gamma, const torch::Tensor& rewards, const torch::Tensor& terminated,
                        const torch::Tensor& q_online_next, const torch::Tensor& q_target_next);

/// Owns the two networks and the optimizer. The 121 encoded inputs (Eq. 11, 6 x 121 each) are computed
/// once; a batch is gathered from them by bin into preallocated tensors. The networks are evaluated with
/// QNetworkImpl::forwardRowReplicated (the same function as the Fig. 6 forward on these inputs, ~3x less
/// work). The target net's Q-values of all 121 bins are cached and refreshed on every sync. Weights are drawn from torch's
/// global generator at construction (seed it first); all other randomness comes from the generators
/// passed in.
class DdqnAgent
{
public:
  /// `states` encoded bins (kStateBins) and `actions` outputs. Throws ConfigError on an invalid config.
  DdqnAgent(const AgentConfig& config, int actions);

  /// Q-values of the online net for a bin (NoGradGuard), into `q` (size actions()).
  void qValues(int bin, std::vector<float>& q);
  /// argmax_a Q(s, a) of the online net (ties: lowest index); `max_q` receives the maximum if non-null.
  int greedyAction(int bin, double* max_q = nullptr);
  /// Epsilon-greedy: u ~ U[0,1) from `rng`; u < epsilon: a uniform action (a second draw), else greedy.
  /// `max_q` gets max_a Q(s, a) of the online net in either case.
  int act(int bin, double epsilon, std::mt19937_64& rng, double* max_q = nullptr);
  /// The draws of act() alone, which do not depend on the weights: the uniform action, or -1 for greedy.
  /// Leaves `rng` exactly as act() would.
  int drawExploration(double epsilon, std::mt19937_64& rng) const;

  /// TD targets for transitions (the inputs built from their bins), with the current networks.
  torch::Tensor targets(const std::vector<Transition>& batch);
  /// One gradient step on a uniform batch of `memory` drawn with `rng`; returns the loss.
  /// Requires memory.size() >= batch_size. A NaN or infinite loss is returned without a step (the networks
  /// and Adam's state stay as they were).
  double trainStep(const ReplayMemory& memory, std::mt19937_64& rng);
  /// One gradient step on the given transitions (any count >= 1); returns the loss (no step if non-finite).
  double trainOn(const std::vector<Transition>& batch);
  /// True when every weight of both networks and every Adam moment is finite.
  bool finite();

  /// Target net <- online net (copy_ of every parameter under NoGradGuard).
  void syncTarget();

  QNetworkImpl& online() { return *online_; }
  QNetworkImpl& target() { return *target_; }
  torch::optim::Adam& optimizer() { return *optimizer_; }
  const AgentConfig& config() const { return config_; }
  const NetworkShape& shape() const { return shape_; }
  int actions() const { return shape_.actions; }
  /// The 121 network inputs [121, 1, 6, 121], row i = bin i.
  const torch::Tensor& encodedStates() const { return encoded_; }

  /// Writes online, target and optimizer state as nested archives "online", "target", "optimizer".
  void save(torch::serialize::OutputArchive& archive);
  /// Reads what save() wrote, checking every parameter's shape first (CheckpointError naming `what`).
  void load(torch::serialize::InputArchive& archive, const std::string& what);

private:
  void allocateBatch(int count);
  /// Gathers the batch of `count` transitions into the preallocated tensors (inputs of distinct bins only).
  void fillBatch(const Transition* const* transitions, int count);
  /// TD targets of the filled batch (no grad) into targets_; `online_folded` = online foldedFc1Weight().
  void computeTargets(int count, const torch::Tensor& online_folded);
  /// The gradient step on the filled batch.
  double update(int count, const torch::Tensor& online_folded);
  void refreshTargetTable();

  AgentConfig config_;
  NetworkShape shape_;
  QNetwork online_{ nullptr };
  QNetwork target_{ nullptr };
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor encoded_;       ///< [121, 1, rows, bins]
  torch::Tensor encoded_rows_;  ///< the first kernel_size rows of encoded_ [121, 1, k, bins]
  torch::Tensor target_table_;  ///< Q(s, .; w_tar) of every bin [121, A]; refreshed on every sync and load
  // Preallocated batch tensors (batch_size rows; narrowed for smaller batches). The networks run on the
  // distinct bins of a batch: states_ holds unique_states_ inputs, next_states_ unique_next_ inputs.
  torch::Tensor unique_state_idx_, unique_next_idx_;  ///< the distinct bins
  torch::Tensor next_idx_;          ///< s' bin of each transition
  torch::Tensor next_inverse_;      ///< row of each transition's s' in next_states_
  torch::Tensor state_action_idx_;  ///< row * actions + a of each transition's Q(s, a) in the flat Q(unique s, .)
  torch::Tensor rewards_, terminated_;
  torch::Tensor states_, next_states_, targets_;
  int unique_states_ = 0;
  int unique_next_ = 0;
  std::vector<int> sample_;
  std::vector<const Transition*> batch_ptrs_;
  std::vector<float> q_scratch_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_DDQN_AGENT_H
