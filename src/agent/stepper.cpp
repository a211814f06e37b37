#include "snake_ddqn/agent/stepper.h"

#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/agent/speculative_stepper.h"

namespace snake_ddqn
{
namespace
{
/// One step after the other on the caller's thread.
class SequentialStepper : public Stepper
{
public:
  SequentialStepper(Environment& env, DdqnAgent& agent, std::mt19937_64& explore_rng)
    : env_(env), agent_(agent), explore_rng_(explore_rng)
  {
  }
  Observation reset(std::uint64_t seed) override { return env_.reset(seed); }
  ActionChoice choose(const Observation& state, double epsilon) override
  {
    ActionChoice c;
    c.epsilon = epsilon;
    c.action = agent_.act(state, epsilon, explore_rng_, &c.max_q);
    return c;
  }
  StepResult step(int action) override { return env_.step(action); }
  void learn(const std::function<void()>& learn, bool, const Observation&, double) override { learn(); }
  double simTime() const override { return env_.info().sim_time.value_or(0.0); }

private:
  Environment& env_;
  DdqnAgent& agent_;
  std::mt19937_64& explore_rng_;
};
}  // namespace

std::unique_ptr<Stepper> makeStepper(bool overlap_physics, Environment& env, DdqnAgent& agent,
                                     std::mt19937_64& explore_rng)
{
  if (overlap_physics && env.deterministicReplay())
    return makeSpeculativeStepper(env, agent, explore_rng);
  return std::make_unique<SequentialStepper>(env, agent, explore_rng);
}

}  // namespace snake_ddqn
