#include "snake_ddqn/agent/q_network.h"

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

namespace
{
// fc1's weight [hidden, C * H * W] (Fig. 6's flatten order c, h, w) summed over the H output rows of the
// convolution and laid out [hidden, W * C] (order w, c) to match rowFeatures(). Forward by H - 1 strided
// additions (much faster here than Tensor::sum over a middle dimension), backward by broadcasting the
// gradient over H.
class RowFold : public torch::autograd::Function<RowFold>
{
public:
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& weight, int64_t hidden,
                               int64_t channels, int64_t rows, int64_t cols)
  {
    ctx->saved_data["hidden"] = hidden;
    ctx->saved_data["channels"] = channels;
    ctx->saved_data["rows"] = rows;
    ctx->saved_data["cols"] = cols;
    const torch::Tensor w = weight.view({ hidden, channels, rows, cols });
    torch::Tensor folded = w.select(2, 0).clone();  // [hidden, C, W]
    for (int64_t r = 1; r < rows; ++r)
      folded.add_(w.select(2, r));
    return folded.permute({ 0, 2, 1 }).reshape({ hidden, cols * channels });
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads)
  {
    const int64_t hidden = ctx->saved_data["hidden"].toInt();
    const int64_t channels = ctx->saved_data["channels"].toInt();
    const int64_t rows = ctx->saved_data["rows"].toInt();
    const int64_t cols = ctx->saved_data["cols"].toInt();
    const torch::Tensor g = grads[0]
                                .view({ hidden, cols, channels })
                                .permute({ 0, 2, 1 })        // [hidden, C, W]
                                .unsqueeze(2)
                                .expand({ hidden, channels, rows, cols })
                                .reshape({ hidden, channels * rows * cols });
    return { g, torch::Tensor(), torch::Tensor(), torch::Tensor(), torch::Tensor() };
  }
};
}  // namespace

torch::Tensor QNetworkImpl::foldedFc1Weight()
{
  const int64_t out_rows = (shape_.rows - shape_.kernel_size) / shape_.stride + 1;
  const int64_t out_cols = (shape_.bins - shape_.kernel_size) / shape_.stride + 1;
  return RowFold::apply(fc1->weight, static_cast<int64_t>(shape_.hidden_units),
                        static_cast<int64_t>(shape_.conv_channels), out_rows, out_cols);
}

torch::Tensor QNetworkImpl::rowFeatures(const torch::Tensor& x_rows)
{
  // The convolution of one output row as a matrix product: patches [B * W, k * k] times the kernels
  // [C, k * k]^T (what Conv2d computes, without its slow small-kernel path). Result [B, W * C], order (w, c).
  const int64_t k = shape_.kernel_size;
  const int64_t batch = x_rows.size(0);
  const int64_t out_cols = (shape_.bins - k) / shape_.stride + 1;
  const torch::Tensor patches = x_rows.select(1, 0)                  // [B, k, bins]
                                    .unfold(2, k, shape_.stride)     // [B, k(row), W, k(col)]
                                    .permute({ 0, 2, 1, 3 })         // [B, W, k(row), k(col)]
                                    .reshape({ batch * out_cols, k * k });
  const torch::Tensor out =
      torch::addmm(conv->bias, patches, conv->weight.view({ shape_.conv_channels, k * k }).t());  // [B * W, C]
  return torch::relu(out).view({ batch, out_cols * shape_.conv_channels });
}

torch::Tensor QNetworkImpl::forwardFolded(const torch::Tensor& x_rows, const torch::Tensor& folded_fc1_weight)
{
  const torch::Tensor hidden = torch::relu(torch::addmm(fc1->bias, rowFeatures(x_rows), folded_fc1_weight.t()));
  return fc2->forward(hidden);
}

torch::Tensor QNetworkImpl::forwardRowReplicated(const torch::Tensor& x_rows)
{
  return forwardFolded(x_rows, foldedFc1Weight());
}

torch::Tensor encodeEveryCode(const ObservationEncoder& encoder)
{
  const int codes = encoder.rowReplicatedCodes();
  torch::Tensor inputs = torch::empty({ codes, 1, encoder.rows(), encoder.columns() }, torch::kFloat32);
  float* data = inputs.data_ptr<float>();
  const std::size_t size = static_cast<std::size_t>(encoder.rows()) * encoder.columns();
  for (int code = 0; code < codes; ++code)
  {
    const ObservationCode c = static_cast<ObservationCode>(code);
    encoder.encode(&c, data + static_cast<std::size_t>(code) * size);
  }
  return inputs;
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
    if (!torch::isfinite(stored).all().item<bool>())
      throw CheckpointError(what + ": parameter '" + item.key() +
                            "' holds NaN or infinite values (written by a run whose learning diverged?)");
    loaded.push_back(stored);
  }
  torch::NoGradGuard no_grad;
  std::size_t i = 0;
  for (auto& item : params)
    item.value().copy_(loaded[i++]);
}

}  // namespace snake_ddqn
