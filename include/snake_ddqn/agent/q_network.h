// The Q-network of Fig. 6 in libtorch. Includes torch: only for src/agent/*.cpp and tests.
#ifndef SNAKE_DDQN_AGENT_Q_NETWORK_H
#define SNAKE_DDQN_AGENT_Q_NETWORK_H

#include <torch/torch.h>

#include <string>
#include <vector>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/task/observation.h"

namespace snake_ddqn
{
/// Input 1@rows x bins -> Conv2d(1, C, k, s) + ReLU -> C@H x W -> flatten -> Linear(hidden) + ReLU ->
/// Linear(actions) (linear output). The paper's shape: 1@6x121 -> 32@3x60 -> 5760 -> 64 -> 3.
/// Weights are initialised as Keras does (the paper's framework): Glorot-uniform kernels, zero biases,
/// drawn from torch's global generator (seed it with torch::manual_seed first).
class QNetworkImpl : public torch::nn::Module
{
public:
  /// Throws std::invalid_argument when the kernel does not fit the input or a size is < 1.
  explicit QNetworkImpl(const NetworkShape& shape);

  /// x [B, 1, rows, bins] -> Q-values [B, actions].
  torch::Tensor forward(const torch::Tensor& x);
  /// The conv + ReLU feature map [B, C, H, W] of x.
  torch::Tensor features(const torch::Tensor& x);
  /// The same Q-values as forward() for inputs whose rows are all equal (every encoded state: V^i replicated
  /// 6 times), computed from their first kernel_size rows `x_rows` [B, 1, kernel_size, bins]. Every output
  /// row of the convolution is then the same, so fc1 acts on one of them through its weight summed over the
  /// output rows: the same function and the same gradients as forward() on the full input (up to float
  /// rounding), with about 1/H of the work (H = 3 for the paper's network). The parameters are unchanged.
  torch::Tensor forwardRowReplicated(const torch::Tensor& x_rows);
  /// fc1's weight summed over the convolution's output rows, [hidden, W * C] (differentiable). Compute it
  /// once per update and pass it to forwardFolded for several batches.
  torch::Tensor foldedFc1Weight();
  /// forwardRowReplicated with a precomputed foldedFc1Weight().
  torch::Tensor forwardFolded(const torch::Tensor& x_rows, const torch::Tensor& folded_fc1_weight);
  /// conv + ReLU of one output row, as a product with the patches of `x_rows`: [B, W * C], order (w, c).
  torch::Tensor rowFeatures(const torch::Tensor& x_rows);

  const NetworkShape& shape() const { return shape_; }

  torch::nn::Conv2d conv{ nullptr };
  torch::nn::Linear fc1{ nullptr };
  torch::nn::Linear fc2{ nullptr };

private:
  NetworkShape shape_;
};
TORCH_MODULE(QNetwork);

/// The inputs of every code of a row-replicated encoder (rowReplicatedCodes() = N > 0):
/// [N, 1, rows, columns], row i = code i.
torch::Tensor encodeEveryCode(const ObservationEncoder& encoder);

/// Copies every parameter of `from` into `to` in place (copy_ under NoGradGuard): the target-net sync.
void copyParameters(QNetworkImpl& from, QNetworkImpl& to);

/// Writes the parameters of `net` by name into `archive`.
void saveParameters(QNetworkImpl& net, torch::serialize::OutputArchive& archive);
/// Reads the parameters of `net` by name from `archive`, checking each stored tensor's shape and dtype
/// before copying it in (torch::load would silently adopt the stored shape). Throws CheckpointError naming
/// `what` (e.g. the file) and the parameter on a missing or mismatched tensor, or one holding NaN or infinite
/// values; `net` is then unchanged.
void loadParameters(QNetworkImpl& net, torch::serialize::InputArchive& archive, const std::string& what);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_Q_NETWORK_H
