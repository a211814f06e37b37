// The overlapped stepper: the physics of step t+1 runs on a second thread during the gradient steps of step t.
#ifndef SNAKE_DDQN_AGENT_SPECULATIVE_STEPPER_H
#define SNAKE_DDQN_AGENT_SPECULATIVE_STEPPER_H

#include <memory>
#include <random>

#include "snake_ddqn/agent/stepper.h"

namespace snake_ddqn
{
/// After step t, the draws of step t+1's epsilon-greedy choice are made on a copy of the exploration
/// generator (they do not depend on the weights) and its physics starts on a second thread with the greedy
/// action of the weights *before* step t's gradient steps. After them the action is chosen again, as the
/// sequential loop does; if it differs, the speculative step is discarded, the episode replayed from
/// reset(seed) and the step redone. So every record, weight and checkpoint is bit-identical to the
/// sequential loop's. `env` must have deterministicReplay(); it is stepped from two threads, never at once.
std::unique_ptr<Stepper> makeSpeculativeStepper(Environment& env, DdqnAgent& agent, std::mt19937_64& explore_rng);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_SPECULATIVE_STEPPER_H
