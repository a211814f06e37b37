// The reinforcement-learning environment interface: the snake task and small test environments implement it.
#ifndef SNAKE_DDQN_RL_ENVIRONMENT_H
#define SNAKE_DDQN_RL_ENVIRONMENT_H

#include <cstdint>

namespace snake_ddqn
{
/// The state of this task is one of a finite set of bins (the paper's i in 0..120); the agent encodes a
/// bin into its network input, so transitions are stored as bins.
struct StepResult
{
  int next_state = 0;       ///< bin of the observed next state
  double reward = 0.0;
  bool terminated = false;  ///< reached a terminal state: no bootstrap in the target
  bool truncated = false;   ///< stopped by the step limit: the target still bootstraps
  bool failed = false;      ///< the simulation blew up; the episode ends and is reported
};

class Environment
{
public:
  virtual ~Environment() = default;
  /// Starts an episode whose randomness comes from `seed`; returns the first state bin.
  virtual int reset(std::uint64_t seed) = 0;
  virtual StepResult step(int action) = 0;
  virtual int observe() const = 0;
  virtual int stateCount() const = 0;
  virtual int actionCount() const = 0;
  /// True if reset(seed) followed by the same actions reproduces the same step results bit for bit, whatever
  /// ran before. The trainer's overlapped loop needs it to redo a step it started with a speculative action.
  virtual bool deterministicReplay() const { return false; }
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_ENVIRONMENT_H
