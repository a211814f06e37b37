// The learned greedy policy, loaded from a training checkpoint, for evaluation. Torch-free header: the ROS
// evaluation node includes it; link snake_ddqn_agent.
#ifndef SNAKE_DDQN_AGENT_GREEDY_POLICY_H
#define SNAKE_DDQN_AGENT_GREEDY_POLICY_H

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/environment.h"

namespace snake_ddqn
{
/// argmax_a Q(s, a) of a checkpoint's online network. The state space has only 121 bins, so load()
/// evaluates the network once for every bin; act() is then a table lookup (no torch, thread-safe).
class GreedyPolicy
{
public:
  /// Loads the online network of a checkpoint (best.pt or latest.pt). Throws CheckpointError for a missing,
  /// corrupt or truncated file, or one whose network has a different input size than the 121 encoded bins.
  static GreedyPolicy load(const std::string& checkpoint_path);

  GreedyPolicy(GreedyPolicy&&) noexcept;
  GreedyPolicy& operator=(GreedyPolicy&&) noexcept;
  ~GreedyPolicy();

  /// Greedy action for a state bin in 0..stateCount()-1 (ties: the lowest action index). Throws
  /// std::out_of_range for a bin outside that range.
  int act(int state_bin) const;
  /// Q(s, a) for every action of a state bin.
  std::vector<double> qValues(int state_bin) const;
  int stateCount() const;
  int actionCount() const;
  const CheckpointInfo& info() const;

private:
  GreedyPolicy();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Outcome of one evaluation episode.
struct EvaluationEpisode
{
  bool reached_goal = false;  ///< ended terminated
  bool failed = false;        ///< simulation blew up
  int steps = 0;
  double reward = 0.0;        ///< sum of rewards
  double wall_time = 0.0;     ///< [s]
};

/// Runs one greedy episode of at most `max_steps` steps from env.reset(seed). `on_step`, if set, is called
/// after every step with (step index 1-based, action, result). Torch-free; works with any policy table.
EvaluationEpisode runGreedyEpisode(Environment& env, const GreedyPolicy& policy, std::uint64_t seed, int max_steps,
                                   const std::function<void(int, int, const StepResult&)>& on_step = {});

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_GREEDY_POLICY_H
