#include "snake_ddqn/q_network.h"

#include <cmath>
#include <stdexcept>

namespace snake_ddqn
{
namespace
{
// Glorot (Xavier) uniform, the Keras default kernel initialiser: U(-a, a), a = sqrt(6 / (fan_in + fan_out)).
void glorotUniform(torch::Tensor& weight, double fan_in, double fan_out)
{
  const double limit = std::sqrt(6.0 / (fan_in + fan_out));
  torch::NoGradGuard no_grad;
  weight.uniform_(-limit, limit);
}
}  // namespace

QNetworkImpl::QNetworkImpl(const NetworkShape& shape) : shape_(shape)
{
  if (shape.kernel_size > shape.rows || shape.kernel_size > shape.bins || shape.stride < 1 ||
      shape.conv_channels < 1 || shape.hidden_units < 1 || shape.actions < 1)
    throw std::invalid_argument("QNetwork: invalid shape " + shape.describe());
  conv = register_module(
      "conv", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, shape.conv_channels, shape.kernel_size)
                                    .stride(shape.stride)
                                    .padding(0)));  // Keras "valid"
  fc1 = register_module("fc1", torch::nn::Linear(shape.flattenSize(), shape.hidden_units));
  fc2 = register_module("fc2", torch::nn::Linear(shape.hidden_units, shape.actions));

  const double k2 = static_cast<double>(shape.kernel_size * shape.kernel_size);
  // Keras' conv fan_in = k*k*in_channels, fan_out = k*k*out_channels.
  glorotUniform(conv->weight, k2 * 1.0, k2 * shape.conv_channels);
  glorotUniform(fc1->weight, shape.flattenSize(), shape.hidden_units);
  glorotUniform(fc2->weight, shape.hidden_units, shape.actions);
  torch::NoGradGuard no_grad;
  conv->bias.zero_();
  fc1->bias.zero_();
  fc2->bias.zero_();
}

torch::Tensor QNetworkImpl::features(const torch::Tensor& x)
{
  return torch::relu(conv->forward(x));
}

torch::Tensor QNetworkImpl::forward(const torch::Tensor& x)
{
  torch::Tensor h = features(x).flatten(1);  // [B, C*H*W] = [B, 5760]
  h = torch::relu(fc1->forward(h));
  return fc2->forward(h);  // linear output
}

void copyParameters(QNetworkImpl& from, QNetworkImpl& to)
{
  torch::NoGradGuard no_grad;
  auto src = from.named_parameters(true);
  auto dst = to.named_parameters(true);
  for (const auto& item : src)
  {
    torch::Tensor* target = dst.find(item.key());
    if (!target || !target->sizes().equals(item.value().sizes()))
      throw std::invalid_argument("copyParameters: networks differ at " + item.key());
    target->copy_(item.value());
  }
}

void saveParameters(QNetworkImpl& net, torch::serialize::OutputArchive& archive)
{
  for (const auto& item : net.named_parameters(true))
    archive.write(item.key(), item.value().detach());
}

void loadParameters(QNetworkImpl& net, torch::serialize::InputArchive& archive, const std::string& what)
{
  auto params = net.named_parameters(true);
  std::vector<torch::Tensor> loaded;
  loaded.reserve(params.size());
  for (const auto& item : params)
  {
    torch::Tensor stored;
    bool found = false;
    try
    {
      found = archive.try_read(item.key(), stored);
    }
    catch (const c10::Error& e)
    {
      throw CheckpointError(what + ": parameter '" + item.key() + "' cannot be read: " + e.what_without_backtrace());
    }
    if (!found || !stored.defined())
      throw CheckpointError(what + ": parameter '" + item.key() + "' is missing");
    if (!stored.sizes().equals(item.value().sizes()) || stored.scalar_type() != item.value().scalar_type())
    {
      std::ostringstream msg;
      msg << what << ": parameter '" << item.key() << "' has shape " << stored.sizes() << " ("
          << stored.scalar_type() << "): expected " << item.value().sizes() << " (" << item.value().scalar_type()
          << ") for the network " << net.shape().describe();
      throw CheckpointError(msg.str());
    }
    loaded.push_back(stored);
  }
  torch::NoGradGuard no_grad;
  std::size_t i = 0;
  for (auto& item : params)
    item.value().copy_(loaded[i++]);
}

}  // namespace snake_ddqn
