#include "snake_ddqn/agent/greedy_policy.h"

#include <chrono>
#include <stdexcept>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/q_network.h"
#include "snake_ddqn/rl/state_encoding.h"

namespace snake_ddqn
{
struct GreedyPolicy::Impl
{
  CheckpointInfo info;
  int states = 0;
  int actions = 0;
  std::vector<double> q;     ///< [states * actions]
  std::vector<int> greedy;   ///< [states]
};

GreedyPolicy::GreedyPolicy() : impl_(std::make_unique<Impl>()) {}
GreedyPolicy::GreedyPolicy(GreedyPolicy&&) noexcept = default;
GreedyPolicy& GreedyPolicy::operator=(GreedyPolicy&&) noexcept = default;
GreedyPolicy::~GreedyPolicy() = default;

GreedyPolicy GreedyPolicy::load(const std::string& checkpoint_path)
{
  GreedyPolicy policy;
  Impl& p = *policy.impl_;
  torch::serialize::InputArchive archive;
  p.info = readCheckpointInfo(checkpoint_path, archive);
  const NetworkShape& shape = p.info.shape;
  if (shape.rows != kStateRows || shape.bins != kStateBins)
    throw CheckpointError(checkpoint_path + ": the checkpoint's network input is " + std::to_string(shape.rows) + "x" +
                          std::to_string(shape.bins) + ": expected " + std::to_string(kStateRows) + "x" +
                          std::to_string(kStateBins) + " (the encoded state)");
  if (shape.flattenSize() < 1 || shape.actions < 1 || shape.hidden_units < 1)
    throw CheckpointError(checkpoint_path + ": the checkpoint's network is invalid: " + shape.describe());

  QNetwork net(shape);
  torch::serialize::InputArchive online;
  try
  {
    if (!archive.try_read("online", online))
      throw CheckpointError(checkpoint_path + ": the checkpoint has no online network");
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(checkpoint_path + ": the online network cannot be read: " + e.what_without_backtrace());
  }
  loadParameters(*net, online, checkpoint_path);
  net->eval();

  torch::Tensor inputs = torch::empty({ kStateBins, 1, kStateRows, kStateBins }, torch::kFloat32);
  float* data = inputs.data_ptr<float>();
  for (int bin = 0; bin < kStateBins; ++bin)
  {
    const auto state = encodeState(bin);
    std::copy(state.begin(), state.end(), data + static_cast<std::size_t>(bin) * state.size());
  }
  torch::Tensor q;
  {
    torch::NoGradGuard no_grad;
    q = net->forward(inputs).to(torch::kFloat64).contiguous();
  }
  p.states = kStateBins;
  p.actions = shape.actions;
  p.q.assign(q.data_ptr<double>(), q.data_ptr<double>() + q.numel());
  p.greedy.resize(static_cast<std::size_t>(p.states));
  for (int s = 0; s < p.states; ++s)
  {
    int best = 0;
    for (int a = 1; a < p.actions; ++a)
      if (p.q[s * p.actions + a] > p.q[s * p.actions + best])
        best = a;
    p.greedy[s] = best;
  }
  return policy;
}

int GreedyPolicy::act(int state_bin) const
{
  if (state_bin < 0 || state_bin >= impl_->states)
    throw std::out_of_range("GreedyPolicy::act: state bin " + std::to_string(state_bin) + " outside 0.." +
                            std::to_string(impl_->states - 1));
  return impl_->greedy[state_bin];
}

std::vector<double> GreedyPolicy::qValues(int state_bin) const
{
  act(state_bin);  // range check
  const auto begin = impl_->q.begin() + state_bin * impl_->actions;
  return std::vector<double>(begin, begin + impl_->actions);
}

int GreedyPolicy::stateCount() const
{
  return impl_->states;
}

int GreedyPolicy::actionCount() const
{
  return impl_->actions;
}

const CheckpointInfo& GreedyPolicy::info() const
{
  return impl_->info;
}

EvaluationEpisode runGreedyEpisode(Environment& env, const GreedyPolicy& policy, std::uint64_t seed, int max_steps,
                                   const std::function<void(int, int, const StepResult&)>& on_step)
{
  if (env.stateCount() != policy.stateCount() || env.actionCount() != policy.actionCount())
    throw std::invalid_argument("runGreedyEpisode: the environment's states/actions differ from the policy's");
  const auto start = std::chrono::steady_clock::now();
  EvaluationEpisode episode;
  int state = env.reset(seed);
  for (int step = 1; step <= max_steps; ++step)
  {
    const int action = policy.act(state);
    const StepResult result = env.step(action);
    episode.steps = step;
    episode.reward += result.reward;
    if (on_step)
      on_step(step, action, result);
    if (result.failed)
    {
      episode.failed = true;
      break;
    }
    if (result.terminated)
    {
      episode.reached_goal = true;
      break;
    }
    if (result.truncated)
      break;
    state = result.next_state;
  }
  episode.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return episode;
}

}  // namespace snake_ddqn
