#include "snake_ddqn/agent/ddqn_agent.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
namespace
{
/// Sets the SSE flush-to-zero and denormals-are-zero modes of this thread for its lifetime.
class DenormalsAreZero
{
public:
#if defined(__SSE__)
  DenormalsAreZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }  // FTZ (bit 15) | DAZ (bit 6)
  ~DenormalsAreZero() { _mm_setcsr(saved_); }
#else
  DenormalsAreZero() = default;
#endif
  DenormalsAreZero(const DenormalsAreZero&) = delete;
  DenormalsAreZero& operator=(const DenormalsAreZero&) = delete;

private:
  unsigned int saved_ = 0;
};

// torch::optim::Adam with its step fused into one pass over each parameter's floats (torch's step makes
// six passes and a temporary per parameter, a quarter of an update's time here). Same state objects and
// keys as Adam, so save()/load() are Adam's. Same update, in float arithmetic (no weight decay, no
// amsgrad: not used here):
//   m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2;  p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)
class FusedAdam : public torch::optim::Adam
{
public:
  using torch::optim::Adam::Adam;

  torch::Tensor step(LossClosure closure = nullptr) override
  {
    TORCH_CHECK(!closure, "FusedAdam: closures are not supported");
    torch::NoGradGuard no_grad;
    // The first moments of weights whose gradient is zero (dead ReLU units) decay by beta1 every step into
    // denormal floats within a few hundred steps, and denormal arithmetic is ~100x slower on x86: flush
    // them to zero for this loop (restored on return).
    const DenormalsAreZero flush_denormals;
    for (auto& group : param_groups_)
    {
      const auto& options = static_cast<const torch::optim::AdamOptions&>(group.options());
      TORCH_CHECK(options.weight_decay() == 0.0 && !options.amsgrad(), "FusedAdam: weight decay/amsgrad unsupported");
      const double beta1 = std::get<0>(options.betas());
      const double beta2 = std::get<1>(options.betas());
      for (auto& p : group.params())
      {
        if (!p.grad().defined())
          continue;
        TORCH_CHECK(p.scalar_type() == torch::kFloat32 && p.is_contiguous() && p.grad().is_contiguous(),
                    "FusedAdam: contiguous float parameters only");
        const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
        auto found = state_.find(key);
        if (found == state_.end())
        {
          auto state = std::make_unique<torch::optim::AdamParamState>();
          state->step(0);
          state->exp_avg(torch::zeros_like(p, torch::MemoryFormat::Preserve));
          state->exp_avg_sq(torch::zeros_like(p, torch::MemoryFormat::Preserve));
          found = state_.emplace(key, std::move(state)).first;
        }
        auto& state = static_cast<torch::optim::AdamParamState&>(*found->second);
        state.step(state.step() + 1);
        const double bias_correction1 = 1.0 - std::pow(beta1, static_cast<double>(state.step()));
        const double bias_correction2 = 1.0 - std::pow(beta2, static_cast<double>(state.step()));
        const float step_size = static_cast<float>(options.lr() / bias_correction1);
        const float inv_sqrt_bc2 = static_cast<float>(1.0 / std::sqrt(bias_correction2));
        const float b1 = static_cast<float>(beta1), c1 = static_cast<float>(1.0 - beta1);
        const float b2 = static_cast<float>(beta2), c2 = static_cast<float>(1.0 - beta2);
        const float eps = static_cast<float>(options.eps());
        float* w = p.data_ptr<float>();
        const float* g = p.grad().data_ptr<float>();
        float* m = state.exp_avg().data_ptr<float>();
        float* v = state.exp_avg_sq().data_ptr<float>();
        const int64_t n = p.numel();
        for (int64_t i = 0; i < n; ++i)
        {
          m[i] = b1 * m[i] + c1 * g[i];
          v[i] = b2 * v[i] + c2 * g[i] * g[i];
          w[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_bc2 + eps);
        }
      }
    }
    return {};
  }
};
}  // namespace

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

DdqnAgent::DdqnAgent(const AgentConfig& config, int actions, std::shared_ptr<const ObservationEncoder> encoder)
  : config_(config), encoder_(std::move(encoder))
{
  config_.validate();
  if (!encoder_)
    throw std::invalid_argument("DdqnAgent: no observation encoder");
  if (actions < 1 || actions > 127)
    throw ConfigError("DdqnAgent: " + std::to_string(actions) + " actions: expected 1..127");
  replicated_codes_ = encoder_->rowReplicatedCodes();
  if (encoder_->codeCount() < 1 || encoder_->codeRange() < 1 ||
      (replicated_codes_ > 0 && (encoder_->codeCount() != 1 || encoder_->codeRange() != replicated_codes_)))
    throw std::invalid_argument("DdqnAgent: an encoder of " + std::to_string(encoder_->codeCount()) + " codes in 0.." +
                                std::to_string(encoder_->codeRange() - 1) + " with " +
                                std::to_string(replicated_codes_) + " row-replicated codes");
  shape_ = networkShapeOf(config_.network, actions, encoder_->rows(), encoder_->columns());
  if (shape_.flattenSize() < 1)
    throw ConfigError("agent: network: the kernel does not fit the input: " + shape_.describe());
  online_ = QNetwork(shape_);
  target_ = QNetwork(shape_);
  for (auto& p : target_->parameters())
    p.set_requires_grad(false);
  copyParameters(*online_, *target_);
  optimizer_ = std::make_unique<FusedAdam>(
      online_->parameters(), torch::optim::AdamOptions(config_.learning_rate)
                                 .betas(std::make_tuple(config_.adam_beta1, config_.adam_beta2))
                                 .eps(config_.adam_epsilon));

  single_input_ = torch::empty({ 1, 1, shape_.rows, shape_.bins }, torch::kFloat32);
  if (rowReplicated())
  {
    encoded_ = encodeEveryCode(*encoder_);
    // Every encoded input has equal rows: the networks run on the first kernel_size rows only
    // (QNetworkImpl::forwardRowReplicated).
    encoded_rows_ = encoded_.narrow(2, 0, shape_.kernel_size).contiguous();
    state_slot_.resize(static_cast<std::size_t>(replicated_codes_));
    next_slot_.resize(static_cast<std::size_t>(replicated_codes_));
    refreshTargetTable();
  }

  allocateBatch(config_.batch_size);
  sample_.reserve(static_cast<std::size_t>(config_.batch_size));
  batch_.reserve(static_cast<std::size_t>(config_.batch_size));
  q_scratch_.resize(static_cast<std::size_t>(actions));
}

void DdqnAgent::refreshTargetTable()
{
  if (!rowReplicated())
    return;
  torch::NoGradGuard no_grad;
  target_table_ = target_->forwardRowReplicated(encoded_rows_).contiguous();
}

torch::Tensor DdqnAgent::input(const Observation& observation)
{
  if (!encoder_->valid(observation))
    throw std::out_of_range("DdqnAgent: an observation of " + std::to_string(observation.size()) +
                            " codes (first " + (observation.size() ? std::to_string(observation[0]) : "-") +
                            "): expected " + std::to_string(encoder_->codeCount()) + " codes in 0.." +
                            std::to_string(encoder_->codeRange() - 1));
  if (rowReplicated())
    return encoded_.narrow(0, observation[0], 1);
  encoder_->encode(observation.data(), single_input_.data_ptr<float>());
  return single_input_;
}

void DdqnAgent::qValues(const Observation& observation, std::vector<float>& q)
{
  const torch::Tensor x = input(observation);
  torch::NoGradGuard no_grad;
  // One state: the plain Fig. 6 forward (a 5760-long dot product per unit) is cheaper than folding fc1.
  const torch::Tensor out = online_->forward(x).contiguous();
  const float* values = out.data_ptr<float>();
  q.assign(values, values + shape_.actions);
}

int DdqnAgent::greedyAction(const Observation& observation, double* max_q)
{
  qValues(observation, q_scratch_);
  int best = 0;
  for (int a = 1; a < shape_.actions; ++a)
    if (q_scratch_[a] > q_scratch_[best])
      best = a;
  if (max_q)
    *max_q = q_scratch_[best];
  return best;
}

int DdqnAgent::act(const Observation& observation, double epsilon, std::mt19937_64& rng, double* max_q)
{
  const int greedy = greedyAction(observation, max_q);
  const int random_action = drawExploration(epsilon, rng);
  return random_action >= 0 ? random_action : greedy;
}

int DdqnAgent::drawExploration(double epsilon, std::mt19937_64& rng) const
{
  if (uniform01(rng) < epsilon)
    return static_cast<int>(uniformIndex(rng, static_cast<std::uint64_t>(shape_.actions)));
  return -1;
}

void DdqnAgent::allocateBatch(int count)
{
  // Every per-transition or per-unique-code tensor has `count` rows (at most `count` distinct codes).
  unique_state_idx_ = torch::empty({ count }, torch::kInt64);
  unique_next_idx_ = torch::empty({ count }, torch::kInt64);
  next_idx_ = torch::empty({ count }, torch::kInt64);
  next_inverse_ = torch::empty({ count }, torch::kInt64);
  state_action_idx_ = torch::empty({ count }, torch::kInt64);
  action_idx_ = torch::empty({ count, 1 }, torch::kInt64);
  rewards_ = torch::empty({ count }, torch::kFloat32);
  terminated_ = torch::empty({ count }, torch::kFloat32);
  const int rows = rowReplicated() ? shape_.kernel_size : shape_.rows;
  states_ = torch::empty({ count, 1, rows, shape_.bins }, torch::kFloat32);
  next_states_ = torch::empty({ count, 1, rows, shape_.bins }, torch::kFloat32);
}

void DdqnAgent::gather(const std::vector<Transition>& transitions)
{
  batch_.clear();
  for (const Transition& t : transitions)
  {
    if (t.state.size() != encoder_->codeCount() || t.next_state.size() != encoder_->codeCount())
      throw std::out_of_range("DdqnAgent: a transition whose observations have another number of codes");
    batch_.push_back({ t.state.data(), t.next_state.data(), t.action, t.reward, t.terminated() });
  }
}

void DdqnAgent::fillBatch(int count)
{
  if (count > next_idx_.size(0))
    allocateBatch(count);
  // A batch of 64 from 121 possible codes repeats codes: each network runs once per distinct code.
  std::fill(state_slot_.begin(), state_slot_.end(), -1);
  std::fill(next_slot_.begin(), next_slot_.end(), -1);
  int64_t* unique_s = unique_state_idx_.data_ptr<int64_t>();
  int64_t* unique_n = unique_next_idx_.data_ptr<int64_t>();
  int64_t* next = next_idx_.data_ptr<int64_t>();
  int64_t* next_inv = next_inverse_.data_ptr<int64_t>();
  int64_t* sa = state_action_idx_.data_ptr<int64_t>();
  float* r = rewards_.data_ptr<float>();
  float* d = terminated_.data_ptr<float>();
  unique_states_ = 0;
  unique_next_ = 0;
  for (int i = 0; i < count; ++i)
  {
    const BatchItem& t = batch_[i];
    const int s = t.state[0], n = t.next_state[0];
    if (s < 0 || s >= replicated_codes_ || n < 0 || n >= replicated_codes_ || t.action < 0 ||
        t.action >= shape_.actions)
      throw std::out_of_range("DdqnAgent: a transition with state, action or next state out of range");
    if (state_slot_[s] < 0)
    {
      state_slot_[s] = unique_states_;
      unique_s[unique_states_++] = s;
    }
    if (next_slot_[n] < 0)
    {
      next_slot_[n] = unique_next_;
      unique_n[unique_next_++] = n;
    }
    sa[i] = static_cast<int64_t>(state_slot_[s]) * shape_.actions + t.action;  // into Q(unique s, .)
    next[i] = n;
    next_inv[i] = next_slot_[n];
    r[i] = t.reward;
    d[i] = t.terminated ? 1.0f : 0.0f;  // truncated transitions still bootstrap
  }
  torch::NoGradGuard no_grad;
  torch::Tensor states = states_.narrow(0, 0, unique_states_);
  torch::Tensor next_states = next_states_.narrow(0, 0, unique_next_);
  torch::index_select_out(states, encoded_rows_, 0, unique_state_idx_.narrow(0, 0, unique_states_));
  torch::index_select_out(next_states, encoded_rows_, 0, unique_next_idx_.narrow(0, 0, unique_next_));
}

void DdqnAgent::computeTargets(int count, const torch::Tensor& online_folded)
{
  torch::NoGradGuard no_grad;
  const torch::Tensor q_target_next = target_table_.index_select(0, next_idx_.narrow(0, 0, count));
  torch::Tensor q_online_next;
  if (config_.target == TargetType::DOUBLE_DQN)
    q_online_next = online_->forwardFolded(next_states_.narrow(0, 0, unique_next_), online_folded)
                        .index_select(0, next_inverse_.narrow(0, 0, count));
  else
    q_online_next = q_target_next;  // unused by Eq. 6
  targets_ = tdTargets(config_.target, config_.gamma, rewards_.narrow(0, 0, count), terminated_.narrow(0, 0, count),
                       q_online_next, q_target_next);
}

double DdqnAgent::update(int count, const torch::Tensor& online_folded)
{
  const torch::Tensor q_unique = online_->forwardFolded(states_.narrow(0, 0, unique_states_), online_folded);
  return step(q_unique.flatten().index_select(0, state_action_idx_.narrow(0, 0, count)));  // Q(s, a)
}

void DdqnAgent::fillAndTargetGeneral(int count)
{
  if (count > next_idx_.size(0))
    allocateBatch(count);
  const std::size_t size = static_cast<std::size_t>(shape_.rows) * shape_.bins;
  float* x = states_.data_ptr<float>();
  float* xn = next_states_.data_ptr<float>();
  int64_t* actions = action_idx_.data_ptr<int64_t>();
  float* r = rewards_.data_ptr<float>();
  float* d = terminated_.data_ptr<float>();
  const int codes = encoder_->codeCount();
  for (int i = 0; i < count; ++i)
  {
    const BatchItem& t = batch_[i];
    if (!encoder_->valid(t.state, codes) || !encoder_->valid(t.next_state, codes) || t.action < 0 ||
        t.action >= shape_.actions)
      throw std::out_of_range("DdqnAgent: a transition with state, action or next state out of range");
    encoder_->encode(t.state, x + i * size);
    encoder_->encode(t.next_state, xn + i * size);
    actions[i] = t.action;
    r[i] = t.reward;
    d[i] = t.terminated ? 1.0f : 0.0f;  // truncated transitions still bootstrap
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor next_states = next_states_.narrow(0, 0, count);
  const torch::Tensor q_target_next = target_->forward(next_states);
  const torch::Tensor q_online_next =
      config_.target == TargetType::DOUBLE_DQN ? online_->forward(next_states) : q_target_next;  // Eq. 6 ignores it
  targets_ = tdTargets(config_.target, config_.gamma, rewards_.narrow(0, 0, count), terminated_.narrow(0, 0, count),
                       q_online_next, q_target_next);
}

double DdqnAgent::step(const torch::Tensor& q)
{
  torch::Tensor loss;
  if (config_.loss == LossType::HUBER)
    loss = torch::huber_loss(q, targets_, at::Reduction::Mean, config_.huber_delta);
  else
    loss = torch::mse_loss(q, targets_);
  const double value = loss.item<double>();
  if (!std::isfinite(value))
    return value;  // no step: a NaN or infinite gradient would poison every weight and Adam's moments
  online_->zero_grad(/*set_to_none=*/true);
  loss.backward();
  if (config_.grad_clip_norm > 0.0)
    torch::nn::utils::clip_grad_norm_(online_->parameters(), config_.grad_clip_norm);
  optimizer_->step();
  return value;
}

bool DdqnAgent::finite()
{
  torch::NoGradGuard no_grad;
  for (QNetworkImpl* net : { &*online_, &*target_ })
    for (const auto& p : net->parameters())
      if (!torch::isfinite(p).all().item<bool>())
        return false;
  for (const auto& entry : optimizer_->state())
  {
    const auto& state = static_cast<const torch::optim::AdamParamState&>(*entry.second);
    if (!torch::isfinite(state.exp_avg()).all().item<bool>() || !torch::isfinite(state.exp_avg_sq()).all().item<bool>())
      return false;
  }
  return true;
}

torch::Tensor DdqnAgent::targets(const std::vector<Transition>& batch)
{
  if (batch.empty())
    throw std::invalid_argument("DdqnAgent::targets: empty batch");
  gather(batch);
  const int count = static_cast<int>(batch.size());
  if (rowReplicated())
  {
    fillBatch(count);
    torch::NoGradGuard no_grad;
    computeTargets(count, online_->foldedFc1Weight());
  }
  else
  {
    fillAndTargetGeneral(count);
  }
  return targets_.clone();
}

double DdqnAgent::trainOnBatch()
{
  const int count = static_cast<int>(batch_.size());
  if (!rowReplicated())
  {
    fillAndTargetGeneral(count);
    const torch::Tensor q_all = online_->forward(states_.narrow(0, 0, count));
    return step(q_all.gather(1, action_idx_.narrow(0, 0, count)).squeeze(1));  // Q(s, a)
  }
  fillBatch(count);
  // fc1's folded weight once per update: detached for the targets, differentiable for the loss.
  const torch::Tensor folded = online_->foldedFc1Weight();
  computeTargets(count, folded.detach());
  return update(count, folded);
}

double DdqnAgent::trainOn(const std::vector<Transition>& batch)
{
  if (batch.empty())
    throw std::invalid_argument("DdqnAgent::trainOn: empty batch");
  gather(batch);
  return trainOnBatch();
}

double DdqnAgent::trainStep(const ReplayMemory& memory, std::mt19937_64& rng)
{
  if (memory.codesPerObservation() != encoder_->codeCount())
    throw std::invalid_argument("DdqnAgent::trainStep: a replay memory of " +
                                std::to_string(memory.codesPerObservation()) + " codes per observation, expected " +
                                std::to_string(encoder_->codeCount()));
  memory.sample(rng, config_.batch_size, sample_);
  batch_.clear();
  for (int index : sample_)
    batch_.push_back({ memory.stateCodes(index), memory.nextStateCodes(index), memory.action(index),
                       memory.reward(index), (memory.flags(index) & kTerminated) != 0 });
  return trainOnBatch();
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
  // Adam's state per parameter, in parameter order. (torch's Optimizer::save keys it by tensor addresses
  // in hash-map order, so two saves of the same state would differ.)
  const auto params = online_->named_parameters(true);
  for (const auto& item : params)
  {
    torch::serialize::OutputArchive entry;
    const auto found = optimizer_->state().find(c10::guts::to_string(item.value().unsafeGetTensorImpl()));
    if (found != optimizer_->state().end())
    {
      const auto& state = static_cast<const torch::optim::AdamParamState&>(*found->second);
      entry.write("step", c10::IValue(static_cast<int64_t>(state.step())));
      entry.write("exp_avg", state.exp_avg(), /*is_buffer=*/true);
      entry.write("exp_avg_sq", state.exp_avg_sq(), /*is_buffer=*/true);
    }
    else
    {
      entry.write("step", c10::IValue(static_cast<int64_t>(0)));  // never stepped
    }
    optimizer_archive.write(item.key(), entry);
  }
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
  // Adam's state, checked like the parameters before it replaces anything.
  std::vector<std::pair<std::string, std::unique_ptr<torch::optim::AdamParamState>>> states;
  try
  {
    for (const auto& item : online_->named_parameters(true))
    {
      torch::serialize::InputArchive entry;
      if (!optimizer_archive.try_read(item.key(), entry))
        throw CheckpointError(what + ": no optimizer state for '" + item.key() + "'");
      c10::IValue step;
      if (!entry.try_read("step", step) || !step.isInt() || step.toInt() < 0)
        throw CheckpointError(what + ": corrupt optimizer step count for '" + item.key() + "'");
      if (step.toInt() == 0)
        continue;
      torch::Tensor exp_avg, exp_avg_sq;
      if (!entry.try_read("exp_avg", exp_avg, true) || !entry.try_read("exp_avg_sq", exp_avg_sq, true) ||
          !exp_avg.sizes().equals(item.value().sizes()) || !exp_avg_sq.sizes().equals(item.value().sizes()) ||
          exp_avg.scalar_type() != torch::kFloat32 || exp_avg_sq.scalar_type() != torch::kFloat32)
        throw CheckpointError(what + ": the optimizer state of '" + item.key() + "' is missing or has another shape");
      if (!torch::isfinite(exp_avg).all().item<bool>() || !torch::isfinite(exp_avg_sq).all().item<bool>())
        throw CheckpointError(what + ": the optimizer state of '" + item.key() + "' holds NaN or infinite values");
      auto state = std::make_unique<torch::optim::AdamParamState>();
      state->step(step.toInt());
      state->exp_avg(exp_avg.contiguous().clone());
      state->exp_avg_sq(exp_avg_sq.contiguous().clone());
      states.emplace_back(c10::guts::to_string(item.value().unsafeGetTensorImpl()), std::move(state));
    }
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(what + ": the optimizer state cannot be read: " + e.what_without_backtrace());
  }
  optimizer_->state().clear();
  for (auto& [key, state] : states)
    optimizer_->state()[key] = std::move(state);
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
