// The Double-DQN learner: online and target Q-networks, Adam, epsilon-greedy acting, the TD update on replay
// batches. Includes torch: only for src/agent/*.cpp and tests.
#ifndef SNAKE_DDQN_AGENT_DDQN_AGENT_H
#define SNAKE_DDQN_AGENT_DDQN_AGENT_H

#include <torch/torch.h>

#include <memory>
#include <random>
#include <vector>

#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/training/replay_memory.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
/// TD targets of a batch (no gradient). rewards [B], terminated [B] (1 = terminal, no bootstrap; a
/// time-limit truncation is not terminal), q_online_next = Q(s', .; w) [B, A], q_target_next =
/// Q(s', .; w_tar) [B, A]:
///   DOUBLE_DQN (Eq. 7): y = r + gamma (1 - terminated) Q(s', argmax_a Q(s', a; w); w_tar)
///   DQN (Eq. 6):        y = r + gamma (1 - terminated) max_a Q(s', a; w_tar)   (q_online_next unused)
torch::Tensor tdTargets(TargetType type, double gamma, const torch::Tensor& rewards, const torch::Tensor& terminated,
                        const torch::Tensor& q_online_next, const torch::Tensor& q_target_next);

/// Owns the two networks and the optimizer; observations come in as codes and the task's encoder
/// (observation.h) makes the network input. Two paths, chosen by the encoder:
///  - fast (ObservationEncoder::rowReplicatedCodes() = N > 0, the paper's task): the N encoded inputs
///    (Eq. 11, 6 x 121 each) are computed once; a batch is gathered from them by code into preallocated
///    tensors, each network runs once per distinct code of the batch with QNetworkImpl::forwardRowReplicated
///    (the same function as the Fig. 6 forward on these inputs, ~3x less work), and the target net's
///    Q-values of all N codes are cached and refreshed on every sync;
///  - general (rows that differ): the batch's observations are encoded into [B, 1, rows, columns] and both
///    networks run the plain Fig. 6 forward.
/// Weights are drawn from torch's global generator at construction (seed it first); all other randomness
/// comes from the generators passed in.
class DdqnAgent
{
public:
  /// `actions` outputs; the input shape comes from `encoder`. Throws ConfigError on an invalid config.
  DdqnAgent(const AgentConfig& config, int actions,
            std::shared_ptr<const ObservationEncoder> encoder = betaBinEncoder());

  /// Q-values of the online net for an observation (NoGradGuard), into `q` (size actions()). Throws
  /// std::out_of_range for an observation the encoder does not accept.
  void qValues(const Observation& observation, std::vector<float>& q);
  /// argmax_a Q(s, a) of the online net (ties: lowest index); `max_q` receives the maximum if non-null.
  int greedyAction(const Observation& observation, double* max_q = nullptr);
  /// Epsilon-greedy: u ~ U[0,1) from `rng`; u < epsilon: a uniform action (a second draw), else greedy.
  /// `max_q` gets max_a Q(s, a) of the online net in either case.
  int act(const Observation& observation, double epsilon, std::mt19937_64& rng, double* max_q = nullptr);
  /// The draws of act() alone, which do not depend on the weights: the uniform action, or -1 for greedy.
  /// Leaves `rng` exactly as act() would.
  int drawExploration(double epsilon, std::mt19937_64& rng) const;

  /// TD targets for transitions (the inputs built from their observations), with the current networks.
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
  const ObservationEncoder& encoder() const { return *encoder_; }
  /// True when the encoder's rows are all equal (the fast path).
  bool rowReplicated() const { return replicated_codes_ > 0; }

  /// Writes online, target and optimizer state as nested archives "online", "target", "optimizer".
  void save(torch::serialize::OutputArchive& archive);
  /// Reads what save() wrote, checking every parameter's shape first (CheckpointError naming `what`).
  void load(torch::serialize::InputArchive& archive, const std::string& what);

private:
  /// One transition of a batch, read in place (from a ReplayMemory slot or a Transition).
  struct BatchItem
  {
    const ObservationCode* state;
    const ObservationCode* next_state;
    int action;
    float reward;
    bool terminated;
  };
  /// Fills batch_ from `transitions`.
  void gather(const std::vector<Transition>& transitions);
  /// The gradient step on batch_ (both paths).
  double trainOnBatch();
  void allocateBatch(int count);
  /// Fast path: gathers batch_ into the preallocated tensors (inputs of distinct codes only).
  void fillBatch(int count);
  /// Fast path: TD targets of the filled batch (no grad) into targets_; `online_folded` = online foldedFc1Weight().
  void computeTargets(int count, const torch::Tensor& online_folded);
  /// Fast path: the gradient step on the filled batch.
  double update(int count, const torch::Tensor& online_folded);
  /// General path: encodes batch_ into states_ and next_states_ [count, 1, rows, columns], then the targets.
  void fillAndTargetGeneral(int count);
  /// The loss of Q(s, a) [count] against targets_, and the Adam step when it is finite.
  double step(const torch::Tensor& q);
  /// The network input [1, 1, rows, columns] of an observation (checked).
  torch::Tensor input(const Observation& observation);
  void refreshTargetTable();

  AgentConfig config_;
  std::shared_ptr<const ObservationEncoder> encoder_;
  int replicated_codes_ = 0;  ///< ObservationEncoder::rowReplicatedCodes(): > 0 on the fast path
  NetworkShape shape_;
  QNetwork online_{ nullptr };
  QNetwork target_{ nullptr };
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor encoded_;       ///< fast path: [N, 1, rows, columns], row i = code i
  torch::Tensor encoded_rows_;  ///< fast path: the first kernel_size rows of encoded_ [N, 1, k, columns]
  torch::Tensor target_table_;  ///< fast path: Q(s, .; w_tar) of every code [N, A]; refreshed on every sync and load
  torch::Tensor single_input_;  ///< general path: one observation's input [1, 1, rows, columns]
  // Preallocated batch tensors (batch_size rows; narrowed for smaller batches). On the fast path the
  // networks run on the distinct codes of a batch: states_ holds unique_states_ inputs, next_states_
  // unique_next_ inputs; on the general path they hold every transition's input.
  torch::Tensor unique_state_idx_, unique_next_idx_;  ///< the distinct codes
  torch::Tensor next_idx_;          ///< s' code of each transition
  torch::Tensor next_inverse_;      ///< row of each transition's s' in next_states_
  torch::Tensor state_action_idx_;  ///< row * actions + a of each transition's Q(s, a) in the flat Q(unique s, .)
  torch::Tensor action_idx_;        ///< general path: a of each transition [count, 1]
  torch::Tensor rewards_, terminated_;
  torch::Tensor states_, next_states_, targets_;
  int unique_states_ = 0;
  int unique_next_ = 0;
  std::vector<int> state_slot_, next_slot_;  ///< fast path: row of each code in states_/next_states_, or -1
  std::vector<int> sample_;
  std::vector<BatchItem> batch_;
  std::vector<float> q_scratch_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_DDQN_AGENT_H
