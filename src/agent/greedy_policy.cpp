#include "snake_ddqn/agent/greedy_policy.h"

#include <stdexcept>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
struct GreedyPolicy::Impl
{
  CheckpointInfo info;
  std::shared_ptr<const ObservationEncoder> encoder;
  int actions = 0;
  int codes = 0;             ///< fast path: the encoder's row-replicated codes; 0 for the general path
  std::vector<double> q;     ///< fast path: [codes * actions]
  std::vector<int> greedy;   ///< fast path: [codes]
  QNetwork net{ nullptr };   ///< general path

  /// Q(s, .) of an observation on the general path.
  std::vector<double> evaluate(const Observation& observation)
  {
    const std::vector<float> x = encoder->input(observation);
    torch::NoGradGuard no_grad;
    const torch::Tensor in =
        torch::from_blob(const_cast<float*>(x.data()), { 1, 1, encoder->rows(), encoder->columns() }, torch::kFloat32);
    const torch::Tensor out = net->forward(in).to(torch::kFloat64).contiguous();
    return std::vector<double>(out.data_ptr<double>(), out.data_ptr<double>() + actions);
  }
  void check(const Observation& observation) const
  {
    if (!encoder->valid(observation))
      throw std::out_of_range("GreedyPolicy: an observation of " + std::to_string(observation.size()) +
                              " codes (first " + (observation.size() ? std::to_string(observation[0]) : "-") +
                              "): expected " + std::to_string(encoder->codeCount()) + " codes in 0.." +
                              std::to_string(encoder->codeRange() - 1));
  }
};

GreedyPolicy::GreedyPolicy() : impl_(std::make_unique<Impl>()) {}
GreedyPolicy::GreedyPolicy(GreedyPolicy&&) noexcept = default;
GreedyPolicy& GreedyPolicy::operator=(GreedyPolicy&&) noexcept = default;
GreedyPolicy::~GreedyPolicy() = default;

namespace
{
int argmax(const double* q, int actions)
{
  int best = 0;
  for (int a = 1; a < actions; ++a)
    if (q[a] > q[best])
      best = a;
  return best;
}
}  // namespace

GreedyPolicy GreedyPolicy::load(const std::string& checkpoint_path, std::shared_ptr<const ObservationEncoder> encoder)
{
  if (!encoder)
    throw std::invalid_argument("GreedyPolicy::load: no observation encoder");
  GreedyPolicy policy;
  Impl& p = *policy.impl_;
  p.encoder = std::move(encoder);
  torch::serialize::InputArchive archive;
  p.info = readCheckpointInfo(checkpoint_path, archive);
  const NetworkShape& shape = p.info.shape;
  if (shape.rows != p.encoder->rows() || shape.bins != p.encoder->columns())
    throw CheckpointError(checkpoint_path + ": the checkpoint's network input is " + std::to_string(shape.rows) + "x" +
                          std::to_string(shape.bins) + ": expected " + std::to_string(p.encoder->rows()) + "x" +
                          std::to_string(p.encoder->columns()) + " (the encoded observation)");
  checkObservation(checkpoint_path, p.info.observation, *p.encoder);
  if (shape.flattenSize() < 1 || shape.actions < 1 || shape.hidden_units < 1)
    throw CheckpointError(checkpoint_path + ": the checkpoint's network is invalid: " + shape.describe());

  QNetwork net(shape);
  torch::serialize::InputArchive online = checkpointSection(archive, "online", checkpoint_path);
  loadParameters(*net, online, checkpoint_path);
  net->eval();
  p.actions = shape.actions;
  p.codes = p.encoder->rowReplicatedCodes();
  if (p.codes == 0)
  {
    p.net = net;
    return policy;
  }

  torch::Tensor q;
  {
    torch::NoGradGuard no_grad;
    q = net->forward(encodeEveryCode(*p.encoder)).to(torch::kFloat64).contiguous();
  }
  p.q.assign(q.data_ptr<double>(), q.data_ptr<double>() + q.numel());
  p.greedy.resize(static_cast<std::size_t>(p.codes));
  for (int s = 0; s < p.codes; ++s)
    p.greedy[s] = argmax(&p.q[static_cast<std::size_t>(s) * p.actions], p.actions);
  return policy;
}

int GreedyPolicy::act(const Observation& observation) const
{
  impl_->check(observation);
  if (impl_->codes > 0)
    return impl_->greedy[observation[0]];
  const std::vector<double> q = impl_->evaluate(observation);
  return argmax(q.data(), impl_->actions);
}

std::vector<double> GreedyPolicy::qValues(const Observation& observation) const
{
  impl_->check(observation);
  if (impl_->codes == 0)
    return impl_->evaluate(observation);
  const auto begin = impl_->q.begin() + observation[0] * impl_->actions;
  return std::vector<double>(begin, begin + impl_->actions);
}

const ObservationEncoder& GreedyPolicy::encoder() const
{
  return *impl_->encoder;
}

int GreedyPolicy::actionCount() const
{
  return impl_->actions;
}

const CheckpointInfo& GreedyPolicy::info() const
{
  return impl_->info;
}

GreedyPolicy loadGreedyPolicy(const std::string& checkpoint_path, std::shared_ptr<const ObservationEncoder> encoder,
                              int action_count, const std::string& sensing_record)
{
  GreedyPolicy policy = GreedyPolicy::load(checkpoint_path, std::move(encoder));
  checkSensing(checkpoint_path, policy.info().sensing, sensing_record);
  if (policy.actionCount() != action_count)
    throw CheckpointError(checkpoint_path + ": a network of " + std::to_string(policy.actionCount()) +
                          " actions: expected " + std::to_string(action_count) + " (one per gait)");
  return policy;
}

}  // namespace snake_ddqn
