// How the trainer takes its environment steps: one after the other, or with the next step's physics
// overlapped with this step's gradient steps (speculative_stepper.h). Both give the same records, weights and
// checkpoints bit for bit; only wall time differs. Torch-free header.
#ifndef SNAKE_DDQN_AGENT_STEPPER_H
#define SNAKE_DDQN_AGENT_STEPPER_H

#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "snake_ddqn/rl/task/environment.h"

namespace snake_ddqn
{
class DdqnAgent;

/// One epsilon-greedy choice.
struct ActionChoice
{
  int action = 0;        ///< gait index to take
  double epsilon = 0.0;  ///< exploration rate it was drawn with
  double max_q = 0.0;    ///< max_a Q(s, a) of the online net in the state it was chosen in
};

/// Environment work a stepper did beyond the steps the trainer took (all zero for the sequential one).
struct StepperStats
{
  long long early_steps = 0;   ///< steps started before their action was final
  long long redone_steps = 0;  ///< of those, steps whose action changed: the episode was replayed, the step redone
};

/// Chooses epsilon-greedy actions with the agent's current weights and the trainer's exploration generator,
/// and steps the environment. The trainer calls, per episode: reset, then per step choose, step, learn.
class Stepper
{
public:
  virtual ~Stepper() = default;
  /// Starts an episode whose randomness comes from `seed`; returns the first observation.
  virtual Observation reset(std::uint64_t seed) = 0;
  /// The epsilon-greedy action in `state` with the weights as they are now.
  virtual ActionChoice choose(const Observation& state, double epsilon) = 0;
  /// Takes `action` (the one choose() returned last).
  virtual StepResult step(int action) = 0;
  /// Runs `learn`, the gradient steps after the step just taken. When `episode_goes_on`, the next step is
  /// taken in `next_state` with `next_epsilon` (a stepper may start it meanwhile).
  virtual void learn(const std::function<void()>& learn, bool episode_goes_on, const Observation& next_state,
                     double next_epsilon) = 0;
  /// Simulated time of the episode up to the last step taken (EnvironmentInfo::sim_time, else 0) [s].
  virtual double simTime() const = 0;
  const StepperStats& stats() const { return stats_; }

protected:
  StepperStats stats_;
};

/// The speculative stepper (speculative_stepper.h) when `overlap_physics` and the environment has
/// deterministicReplay(), else the sequential one. `agent` and `explore_rng` must outlive it.
std::unique_ptr<Stepper> makeStepper(bool overlap_physics, Environment& env, DdqnAgent& agent,
                                     std::mt19937_64& explore_rng);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_STEPPER_H
