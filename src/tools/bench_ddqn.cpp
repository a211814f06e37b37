// Benchmark of the Double-DQN update, batch 64, the paper's network (Fig. 6), on a replay memory
// filled to capacity with random transitions (uniform state bins and actions, rewards of Eq. 12's range, 2 %
// terminal):
//   agent   DdqnAgent::trainStep, the project's update (row-replicated network, distinct bins, cached target
//           table, fused Adam): what training runs;
//   plain   the textbook update in libtorch, written as a Python user writes it (and as
//           scripts/bench_ddqn_torch.py does): Fig. 6 forward on the full 6 x 121 inputs of s (online) and s'
//           (online and target), MSE loss, backward, torch's Adam. Same library as the Python script, so
//           agent / plain separates the algorithmic shortcuts from the language.
// Also times DdqnAgent::act (one greedy forward, what every environment step costs the actor), and with
// --impl agent the agent's general path (an encoder whose rows differ: one random bin per row, so each
// input is encoded and both networks run the plain Fig. 6 forward on the batch): agent_..._general_*.
//
//   bench_ddqn --impl agent|plain [--threads N] [--blas-threads M] [--updates K] [--reps R]
// --threads sets torch's intra-op threads and OpenBLAS's (configureTorchThreads, as training does);
// --blas-threads then overrides OpenBLAS's alone (to tell the two thread pools apart).
//
// FLOPs of one update (the textbook count, the same for every implementation, so GFLOP/s compare):
//   forward of one input F = 2 (C H W k^2 + C H W * hidden + hidden * A) = 2 (23040 + 368640 + 192) = 783744
//   update = B (F [online, s] + F [online, s'] + F [target, s'] + 2 F [backward of online, s]) = 5 B F
//          = 250.8 MFLOP for B = 64.
// The backward is counted as 2 F (weight and input gradients of every layer); exactly it is 2 F less the
// conv layer's input gradient, which is never needed (247.9 MFLOP in all). The agent path executes far
// less than this (one conv row per input, each distinct bin once, the target net's Q of all bins cached):
// agent_executed_mflop estimates that from the expected number of distinct bins in a batch.
#include <dlfcn.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "bench_common.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/agent/torch_threads.h"

namespace
{
using namespace snake_ddqn;

/// The textbook Double-DQN step on full inputs, torch's Adam.
class PlainUpdate
{
public:
  PlainUpdate(const AgentConfig& config, const NetworkShape& shape)
    : config_(config), online_(shape), target_(shape)
  {
    for (auto& p : target_->parameters())
      p.set_requires_grad(false);
    copyParameters(*online_, *target_);
    optimizer_ = std::make_unique<torch::optim::Adam>(
        online_->parameters(), torch::optim::AdamOptions(config.learning_rate)
                                   .betas(std::make_tuple(config.adam_beta1, config.adam_beta2))
                                   .eps(config.adam_epsilon));
    table_ = torch::empty({ kStateBins, 1, kStateRows, kStateBins });
    float* data = table_.data_ptr<float>();
    for (int bin = 0; bin < kStateBins; ++bin)
    {
      const auto s = encodeState(bin);
      std::copy(s.begin(), s.end(), data + static_cast<std::size_t>(bin) * s.size());
    }
  }

  double step(const ReplayMemory& memory, std::mt19937_64& rng)
  {
    const int batch = config_.batch_size;
    memory.sample(rng, batch, sample_);
    torch::Tensor s_idx = torch::empty({ batch }, torch::kInt64), n_idx = torch::empty({ batch }, torch::kInt64);
    torch::Tensor a_idx = torch::empty({ batch, 1 }, torch::kInt64);
    torch::Tensor r = torch::empty({ batch }), done = torch::empty({ batch });
    for (int i = 0; i < batch; ++i)
    {
      const int slot = sample_[static_cast<std::size_t>(i)];
      s_idx.data_ptr<int64_t>()[i] = memory.stateCodes(slot)[0];
      n_idx.data_ptr<int64_t>()[i] = memory.nextStateCodes(slot)[0];
      a_idx.data_ptr<int64_t>()[i] = memory.action(slot);
      r.data_ptr<float>()[i] = memory.reward(slot);
      done.data_ptr<float>()[i] = (memory.flags(slot) & kTerminated) != 0 ? 1.0f : 0.0f;
    }
    const torch::Tensor states = table_.index_select(0, s_idx);
    const torch::Tensor next = table_.index_select(0, n_idx);
    torch::Tensor y;
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor best = online_->forward(next).argmax(1, true);
      const torch::Tensor value = target_->forward(next).gather(1, best).squeeze(1);
      y = r + config_.gamma * (1.0 - done) * value;
    }
    const torch::Tensor q = online_->forward(states).gather(1, a_idx).squeeze(1);
    const torch::Tensor loss = torch::mse_loss(q, y);
    optimizer_->zero_grad();
    loss.backward();
    optimizer_->step();
    return loss.item<double>();
  }

private:
  AgentConfig config_;
  QNetwork online_, target_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor table_;
  std::vector<int> sample_;
};

/// A replay memory filled to `capacity` with random transitions of `codes` bins per observation.
ReplayMemory randomMemory(int capacity, int codes, int actions)
{
  ReplayMemory memory(capacity, codes);
  std::mt19937_64 fill(42);
  std::vector<ObservationCode> s(static_cast<std::size_t>(codes)), n(s.size());
  for (int i = 0; i < capacity; ++i)
  {
    Transition t;
    for (auto& c : s)
      c = static_cast<ObservationCode>(fill() % kStateBins);
    t.state = Observation(s);
    t.action = static_cast<std::int8_t>(fill() % actions);
    for (auto& c : n)
      c = static_cast<ObservationCode>(fill() % kStateBins);
    t.next_state = Observation(n);
    const bool terminal = fill() % 50 == 0;
    t.flags = terminal ? kTerminated : 0;
    t.reward = terminal ? 100.0f : static_cast<float>(-1.0 - 9.0 * static_cast<double>(fill() % 1000) / 1000.0);
    memory.push(t);
  }
  return memory;
}

/// Median updates/s of `update` over `reps` runs of `updates` calls, after a warm-up (allocator, OpenBLAS
/// buffers, Adam state); `cpu_rates` gets the per-CPU-second rates if non-null.
template <typename Update>
double updateRate(Update&& update, int updates, int reps, double& loss_sum, std::vector<double>* cpu_rates = nullptr)
{
  for (int i = 0; i < 30; ++i)
    update();
  std::vector<double> rates;
  for (int r = 0; r < reps; ++r)
  {
    const double w0 = bench::wallSeconds();
    const double c0 = bench::processCpuSeconds();
    for (int i = 0; i < updates; ++i)
      loss_sum += update();
    const double wall = bench::wallSeconds() - w0;
    rates.push_back(updates / wall);
    if (cpu_rates)
      cpu_rates->push_back(updates / (bench::processCpuSeconds() - c0));
  }
  return bench::median(rates);
}
}  // namespace

int main(int argc, char** argv)
{
  std::string impl;
  int threads = 1, blas_threads = 0, updates = 300, reps = 5;
  CommandLine cli("bench_ddqn", "  Prints RESULT lines; exit status: 0 done, 2 bad arguments");
  cli.choice("--impl", impl, { "agent", "plain" }, "the project's update or the textbook one", true)
      .integer("--threads", threads, 1, 256, "torch intra-op threads (and OpenBLAS's)")
      .integer("--blas-threads", blas_threads, 0, 256, "OpenBLAS threads alone; 0 = as --threads")
      .integer("--updates", updates, 1, 100000000, "updates per repetition")
      .integer("--reps", reps, 1, 100000, "repetitions (the median is printed)");
  cli.parse(argc, argv);
  configureTorchThreads(threads, 1);
  if (blas_threads > 0)
  {
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      set(blas_threads);
  }
  torch::manual_seed(1);
  const AgentConfig config;  // the paper's Table I
  const int actions = 3;

  const ReplayMemory memory = randomMemory(config.replay_capacity, 1, actions);

  std::mt19937_64 rng(3);
  DdqnAgent agent(config, actions);
  std::unique_ptr<PlainUpdate> plain;
  if (impl == "plain")
    plain = std::make_unique<PlainUpdate>(config, agent.shape());
  auto update = [&]() { return plain ? plain->step(memory, rng) : agent.trainStep(memory, rng); };

  std::vector<double> cpu_rates;
  double loss_sum = 0.0;
  const double ups = updateRate(update, updates, reps, loss_sum, &cpu_rates);
  const std::string p =
      impl + "_t" + std::to_string(threads) + (blas_threads > 0 ? "b" + std::to_string(blas_threads) : "") + "_";
  const double nominal_flop = 5.0 * config.batch_size * 2.0 * (23040.0 + 368640.0 + 192.0);
  bench::printResult(p + "updates_per_s", ups, "updates/s");
  bench::printResult(p + "update_ms", 1e3 / ups, "ms");
  bench::printResult(p + "cpu_updates_per_s", bench::median(cpu_rates), "updates/s(cpu)");
  bench::printResult(p + "gflops", nominal_flop * ups * 1e-9, "GFLOP/s");
  bench::printResult(p + "mean_loss", loss_sum / (static_cast<double>(reps) * updates), "1");
  if (impl == "agent")
  {
    // Expected distinct bins among 64 transitions of this memory (for the executed-work estimate).
    std::mt19937_64 probe(11);
    std::vector<int> idx;
    double distinct_s = 0.0, distinct_n = 0.0;
    const int probes = 200;
    for (int k = 0; k < probes; ++k)
    {
      memory.sample(probe, config.batch_size, idx);
      std::vector<bool> seen_s(kStateBins), seen_n(kStateBins);
      for (int i : idx)
      {
        distinct_s += !seen_s[memory.stateCodes(i)[0]];
        seen_s[memory.stateCodes(i)[0]] = true;
        distinct_n += !seen_n[memory.nextStateCodes(i)[0]];
        seen_n[memory.nextStateCodes(i)[0]] = true;
      }
    }
    distinct_s /= probes;
    distinct_n /= probes;
    // One folded input: 1 conv row (60 x 32 x 4 MACs), fc1 on 1920 inputs, fc2; fold of fc1 (5760 x 64 adds).
    const double row_flop = 2.0 * (60.0 * 32 * 4 + 1920.0 * 64 + 64.0 * 3);
    const double executed = (3.0 * distinct_s + distinct_n) * row_flop + 2.0 * 5760 * 64;
    bench::printResult(p + "distinct_bins_per_batch", distinct_s, "bins");
    bench::printResult(p + "executed_mflop", executed * 1e-6, "MFLOP");
    bench::printResult(p + "executed_gflops", executed * ups * 1e-9, "GFLOP/s");

    // The actor: one greedy forward per environment step.
    std::vector<double> act_rates;
    double max_q = 0.0;
    long long sink = 0;
    for (int r = 0; r < reps; ++r)
    {
      const double w0 = bench::wallSeconds();
      for (int i = 0; i < 2000; ++i)
        sink += agent.act(Observation(i % kStateBins), 0.0, rng, &max_q);
      act_rates.push_back(2000.0 / (bench::wallSeconds() - w0));
    }
    bench::printResult(p + "act_per_s", bench::median(act_rates) + 0.0 * static_cast<double>(sink), "calls/s");

    // The general path (rows that differ, here one random bin per row): every input encoded, the plain
    // Fig. 6 forward on the whole batch, no target cache.
    const ReplayMemory rows_memory = randomMemory(config.replay_capacity, kStateRows, actions);
    DdqnAgent general(config, actions, std::make_shared<BinRowsEncoder>(kStateRows));
    double general_loss = 0.0;
    const double general_ups =
        updateRate([&]() { return general.trainStep(rows_memory, rng); }, updates, reps, general_loss);
    bench::printResult(p + "general_updates_per_s", general_ups, "updates/s");
    bench::printResult(p + "general_update_ms", 1e3 / general_ups, "ms");
  }
  bench::printResult(p + "nominal_mflop", nominal_flop * 1e-6, "MFLOP");
  return 0;
}
