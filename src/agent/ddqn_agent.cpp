#include "snake_ddqn/ddqn_agent.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "snake_ddqn/random_utils.h"
#include "snake_ddqn/state_encoding.h"

namespace snake_ddqn
{
torch::Tensor tdTargets(TargetType type, double gamma, const torch::Tensor& rewards, const torch::Tensor& terminated,
                        const torch::Tensor& q_online_next, const torch::Tensor& q_target_next)
{
  torch::NoGradGuard no_grad;
  torch::Tensor next_value;
  if (type == TargetType::DOUBLE_DQN)
  {
    // Eq. 7: the online net selects, the target net evaluates.
    const torch::Tensor best = q_online_next.argmax(1, /*keepdim=*/true);
    next_value = q_target_next.gather(1, best).squeeze(1);
  }
  else
  {
    // Eq. 6: the target net selects and evaluates.
    next_value = std::get<0>(q_target_next.max(1));
  }
  return rewards + gamma * (1.0 - terminated) * next_value;
}

DdqnAgent::DdqnAgent(const AgentConfig& config, int actions) : config_(config)
{
  config_.validate();
  if (actions < 1 || actions > 127)
    throw ConfigError("DdqnAgent: " + std::to_string(actions) + " actions: expected 1..127");
  shape_ = networkShapeOf(config_.network, actions);
  if (shape_.flattenSize() < 1)
    throw ConfigError("agent: network: the kernel does not fit the input: " + shape_.describe());
  online_ = QNetwork(shape_);
  target_ = QNetwork(shape_);
  for (auto& p : target_->parameters())
    p.set_requires_grad(false);
  copyParameters(*online_, *target_);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      online_->parameters(), torch::optim::AdamOptions(config_.learning_rate)
                                 .betas(std::make_tuple(config_.adam_beta1, config_.adam_beta2))
                                 .eps(config_.adam_epsilon));

  encoded_ = torch::empty({ kStateBins, 1, kStateRows, kStateBins }, torch::kFloat32);
  float* data = encoded_.data_ptr<float>();
  for (int bin = 0; bin < kStateBins; ++bin)
  {
    const auto state = encodeState(bin);
    std::copy(state.begin(), state.end(), data + static_cast<std::size_t>(bin) * state.size());
  }
  refreshTargetTable();

  const int b = config_.batch_size;
  state_idx_ = torch::empty({ b }, torch::kInt64);
  next_idx_ = torch::empty({ b }, torch::kInt64);
  action_idx_ = torch::empty({ b, 1 }, torch::kInt64);
  rewards_ = torch::empty({ b }, torch::kFloat32);
  terminated_ = torch::empty({ b }, torch::kFloat32);
  states_ = torch::empty({ b, 1, kStateRows, kStateBins }, torch::kFloat32);
  next_states_ = torch::empty({ b, 1, kStateRows, kStateBins }, torch::kFloat32);
  sample_.reserve(static_cast<std::size_t>(b));
  batch_ptrs_.reserve(static_cast<std::size_t>(b));
  q_scratch_.resize(static_cast<std::size_t>(actions));
}

void DdqnAgent::refreshTargetTable()
{
  torch::NoGradGuard no_grad;
  target_table_ = target_->forward(encoded_).contiguous();
}

void DdqnAgent::qValues(int bin, std::vector<float>& q)
{
  if (bin < 0 || bin >= kStateBins)
    throw std::out_of_range("DdqnAgent: state bin " + std::to_string(bin) + " outside 0.." +
                            std::to_string(kStateBins - 1));
  torch::NoGradGuard no_grad;
  const torch::Tensor out = online_->forward(encoded_.narrow(0, bin, 1)).contiguous();
  const float* values = out.data_ptr<float>();
  q.assign(values, values + shape_.actions);
}

int DdqnAgent::greedyAction(int bin, double* max_q)
{
  qValues(bin, q_scratch_);
  int best = 0;
  for (int a = 1; a < shape_.actions; ++a)
    if (q_scratch_[a] > q_scratch_[best])
      best = a;
  if (max_q)
    *max_q = q_scratch_[best];
  return best;
}

int DdqnAgent::act(int bin, double epsilon, std::mt19937_64& rng, double* max_q)
{
  const int greedy = greedyAction(bin, max_q);
  if (uniform01(rng) < epsilon)
    return static_cast<int>(uniformIndex(rng, static_cast<std::uint64_t>(shape_.actions)));
  return greedy;
}

void DdqnAgent::fillBatch(const Transition* const* transitions, int count)
{
  if (count > state_idx_.size(0))
  {
    state_idx_ = torch::empty({ count }, torch::kInt64);
    next_idx_ = torch::empty({ count }, torch::kInt64);
    action_idx_ = torch::empty({ count, 1 }, torch::kInt64);
    rewards_ = torch::empty({ count }, torch::kFloat32);
    terminated_ = torch::empty({ count }, torch::kFloat32);
    states_ = torch::empty({ count, 1, kStateRows, kStateBins }, torch::kFloat32);
    next_states_ = torch::empty({ count, 1, kStateRows, kStateBins }, torch::kFloat32);
  }
  int64_t* s = state_idx_.data_ptr<int64_t>();
  int64_t* n = next_idx_.data_ptr<int64_t>();
  int64_t* a = action_idx_.data_ptr<int64_t>();
  float* r = rewards_.data_ptr<float>();
  float* d = terminated_.data_ptr<float>();
  for (int i = 0; i < count; ++i)
  {
    const Transition& t = *transitions[i];
    if (t.state < 0 || t.state >= kStateBins || t.next_state < 0 || t.next_state >= kStateBins || t.action < 0 ||
        t.action >= shape_.actions)
      throw std::out_of_range("DdqnAgent: a transition with state, action or next state out of range");
    s[i] = t.state;
    n[i] = t.next_state;
    a[i] = t.action;
    r[i] = t.reward;
    d[i] = t.terminated() ? 1.0f : 0.0f;  // truncated transitions still bootstrap
  }
  torch::NoGradGuard no_grad;
  torch::Tensor states = states_.narrow(0, 0, count);
  torch::Tensor next_states = next_states_.narrow(0, 0, count);
  torch::index_select_out(states, encoded_, 0, state_idx_.narrow(0, 0, count));
  torch::index_select_out(next_states, encoded_, 0, next_idx_.narrow(0, 0, count));
}

void DdqnAgent::computeTargets(int count)
{
  torch::NoGradGuard no_grad;
  const torch::Tensor next_idx = next_idx_.narrow(0, 0, count);
  const torch::Tensor q_target_next = target_table_.index_select(0, next_idx);
  torch::Tensor q_online_next;
  if (config_.target == TargetType::DOUBLE_DQN)
    q_online_next = online_->forward(next_states_.narrow(0, 0, count));
  else
    q_online_next = q_target_next;  // unused by Eq. 6
  targets_ = tdTargets(config_.target, config_.gamma, rewards_.narrow(0, 0, count), terminated_.narrow(0, 0, count),
                       q_online_next, q_target_next);
}

double DdqnAgent::update(int count)
{
  const torch::Tensor q_all = online_->forward(states_.narrow(0, 0, count));
  const torch::Tensor q = q_all.gather(1, action_idx_.narrow(0, 0, count)).squeeze(1);
  torch::Tensor loss;
  if (config_.loss == LossType::HUBER)
    loss = torch::huber_loss(q, targets_, at::Reduction::Mean, config_.huber_delta);
  else
    loss = torch::mse_loss(q, targets_);
  optimizer_->zero_grad();
  loss.backward();
  if (config_.grad_clip_norm > 0.0)
    torch::nn::utils::clip_grad_norm_(online_->parameters(), config_.grad_clip_norm);
  optimizer_->step();
  return loss.item<double>();
}

torch::Tensor DdqnAgent::targets(const std::vector<Transition>& batch)
{
  if (batch.empty())
    throw std::invalid_argument("DdqnAgent::targets: empty batch");
  batch_ptrs_.clear();
  for (const Transition& t : batch)
    batch_ptrs_.push_back(&t);
  fillBatch(batch_ptrs_.data(), static_cast<int>(batch.size()));
  computeTargets(static_cast<int>(batch.size()));
  return targets_.clone();
}

double DdqnAgent::trainOn(const std::vector<Transition>& batch)
{
  if (batch.empty())
    throw std::invalid_argument("DdqnAgent::trainOn: empty batch");
  batch_ptrs_.clear();
  for (const Transition& t : batch)
    batch_ptrs_.push_back(&t);
  const int count = static_cast<int>(batch.size());
  fillBatch(batch_ptrs_.data(), count);
  computeTargets(count);
  return update(count);
}

double DdqnAgent::trainStep(const ReplayMemory& memory, std::mt19937_64& rng)
{
  const int count = config_.batch_size;
  memory.sample(rng, count, sample_);
  batch_ptrs_.clear();
  for (int index : sample_)
    batch_ptrs_.push_back(&memory.at(index));
  fillBatch(batch_ptrs_.data(), count);
  computeTargets(count);
  return update(count);
}

void DdqnAgent::syncTarget()
{
  copyParameters(*online_, *target_);
  refreshTargetTable();
}

void DdqnAgent::save(torch::serialize::OutputArchive& archive)
{
  torch::serialize::OutputArchive online_archive, target_archive, optimizer_archive;
  saveParameters(*online_, online_archive);
  saveParameters(*target_, target_archive);
  optimizer_->save(optimizer_archive);
  archive.write("online", online_archive);
  archive.write("target", target_archive);
  archive.write("optimizer", optimizer_archive);
}

void DdqnAgent::load(torch::serialize::InputArchive& archive, const std::string& what)
{
  torch::serialize::InputArchive online_archive, target_archive, optimizer_archive;
  try
  {
    archive.read("online", online_archive);
    archive.read("target", target_archive);
    archive.read("optimizer", optimizer_archive);
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(what + ": missing network or optimizer state: " + e.what_without_backtrace());
  }
  loadParameters(*online_, online_archive, what + " (online net)");
  loadParameters(*target_, target_archive, what + " (target net)");
  try
  {
    optimizer_->load(optimizer_archive);
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(what + ": the optimizer state cannot be read: " + e.what_without_backtrace());
  }
  // The configured hyper-parameters stay in effect (a resumed run may change them deliberately).
  for (auto& group : optimizer_->param_groups())
  {
    auto& options = static_cast<torch::optim::AdamOptions&>(group.options());
    options.lr(config_.learning_rate);
    options.betas(std::make_tuple(config_.adam_beta1, config_.adam_beta2));
    options.eps(config_.adam_epsilon);
  }
  refreshTargetTable();
}

}  // namespace snake_ddqn
