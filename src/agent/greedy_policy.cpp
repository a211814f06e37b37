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
  std::vector<CheckpointInfo> members;  ///< every member's, in order (one unless an ensemble)
  std::shared_ptr<const ObservationEncoder> encoder;
  int actions = 0;
  int codes = 0;             ///< fast path: the encoder's row-replicated codes; 0 for the general path
  std::vector<double> q;     ///< fast path: [codes * actions]
  std::vector<int> greedy;   ///< fast path: [codes]
  std::vector<QNetwork> nets;  ///< general path: one network per member

  /// Q(s, .) of an observation on the general path: the members' mean.
  std::vector<double> evaluate(const Observation& observation)
  {
    const std::vector<float> x = encoder->input(observation);
    torch::NoGradGuard no_grad;
    const torch::Tensor in =
        torch::from_blob(const_cast<float*>(x.data()), { 1, 1, encoder->rows(), encoder->columns() }, torch::kFloat32);
    return meanQ(in);
  }
  /// The members' mean Q of a batch of encoded inputs, [batch * actions]; members summed in order, so the
  /// mean of one member is its own Q.
  std::vector<double> meanQ(const torch::Tensor& in)
  {
    torch::Tensor sum;
    for (QNetwork& net : nets)
    {
      torch::Tensor q = net->forward(in).to(torch::kFloat64);
      sum = sum.defined() ? sum + q : q;
    }
    sum = (sum / static_cast<double>(nets.size())).contiguous();  // x / 1.0 is x: one member is its own Q
    return std::vector<double>(sum.data_ptr<double>(), sum.data_ptr<double>() + sum.numel());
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
  return loadEnsemble({ checkpoint_path }, std::move(encoder));
}

GreedyPolicy GreedyPolicy::loadEnsemble(const std::vector<std::string>& checkpoint_paths,
                                        std::shared_ptr<const ObservationEncoder> encoder)
{
  if (!encoder)
    throw std::invalid_argument("GreedyPolicy::load: no observation encoder");
  if (checkpoint_paths.empty())
    throw std::invalid_argument("GreedyPolicy::loadEnsemble: no checkpoint");
  GreedyPolicy policy;
  Impl& p = *policy.impl_;
  p.encoder = std::move(encoder);
  std::string sensing;  // the first sensing record among the members
  for (const std::string& checkpoint_path : checkpoint_paths)
  {
    torch::serialize::InputArchive archive;
    CheckpointInfo info = readCheckpointInfo(checkpoint_path, archive);
    const NetworkShape& shape = info.shape;
    if (shape.rows != p.encoder->rows() || shape.bins != p.encoder->columns())
      throw CheckpointError(checkpoint_path + ": the checkpoint's network input is " + std::to_string(shape.rows) +
                            "x" + std::to_string(shape.bins) + ": expected " + std::to_string(p.encoder->rows()) +
                            "x" + std::to_string(p.encoder->columns()) + " (the encoded observation)");
    checkObservation(checkpoint_path, info.observation, *p.encoder);
    if (shape.flattenSize() < 1 || shape.actions < 1 || shape.hidden_units < 1)
      throw CheckpointError(checkpoint_path + ": the checkpoint's network is invalid: " + shape.describe());
    if (!p.members.empty() && shape.actions != p.members.front().shape.actions)
      throw CheckpointError(checkpoint_path + ": a network of " + std::to_string(shape.actions) + " actions: " +
                            p.members.front().path + ", the ensemble's first member, has " +
                            std::to_string(p.members.front().shape.actions));
    // A member without a sensing record predates it and loads as any run's (checkSensing); the others must
    // agree with the first that has one.
    if (sensing.empty())
      sensing = info.sensing;
    else if (!info.sensing.empty())
      checkSensing(checkpoint_path, info.sensing, sensing);
    QNetwork net(shape);
    torch::serialize::InputArchive online = checkpointSection(archive, "online", checkpoint_path);
    loadParameters(*net, online, checkpoint_path);
    net->eval();
    p.nets.push_back(net);
    p.members.push_back(std::move(info));
  }
  p.actions = p.members.front().shape.actions;
  p.codes = p.encoder->rowReplicatedCodes();
  if (p.codes == 0)
    return policy;

  {
    torch::NoGradGuard no_grad;
    p.q = p.meanQ(encodeEveryCode(*p.encoder));
  }
  p.nets.clear();  // the fast path needs only the table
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
  return impl_->members.front();
}

const std::vector<CheckpointInfo>& GreedyPolicy::members() const
{
  return impl_->members;
}

GreedyPolicy loadGreedyPolicy(const std::string& checkpoint_path, std::shared_ptr<const ObservationEncoder> encoder,
                              int action_count, const std::string& sensing_record)
{
  return loadGreedyPolicy(std::vector<std::string>{ checkpoint_path }, std::move(encoder), action_count,
                          sensing_record);
}

GreedyPolicy loadGreedyPolicy(const std::vector<std::string>& checkpoint_paths,
                              std::shared_ptr<const ObservationEncoder> encoder, int action_count,
                              const std::string& sensing_record)
{
  GreedyPolicy policy = GreedyPolicy::loadEnsemble(checkpoint_paths, std::move(encoder));
  for (const CheckpointInfo& member : policy.members())
    checkSensing(member.path, member.sensing, sensing_record);
  if (policy.actionCount() != action_count)
    throw CheckpointError(policy.info().path + ": a network of " + std::to_string(policy.actionCount()) +
                          " actions: expected " + std::to_string(action_count) + " (one per gait)");
  return policy;
}

}  // namespace snake_ddqn
