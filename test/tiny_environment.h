// A tiny deterministic environment over the 121 state bins, for testing the agent without physics.
#ifndef SNAKE_DDQN_TEST_TINY_ENVIRONMENT_H
#define SNAKE_DDQN_TEST_TINY_ENVIRONMENT_H

#include <cmath>
#include <memory>
#include <cstdint>
#include <random>

#include "snake_ddqn/rl/task/environment.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
namespace test
{
/// Like the snake task reduced to its heading error: the state is a bin (the paper's i), the goal is the
/// centre bin 60 (beta = 0). Action 0 ("rectilinear") keeps the bin, action 1 lowers it by kMove, action 2
/// raises it by kMove (clamped to 0..120). Reaching |bin - 60| <= kGoalHalfWidth ends the episode with +100;
/// otherwise the reward is Eq. 12's -1 - |beta / 20| with beta = 3 (bin - 60). The optimal policy: action 2
/// below the goal, action 1 above it.
class TinyEnvironment : public Environment
{
public:
  static constexpr int kMove = 8;
  static constexpr int kGoalHalfWidth = 4;
  static constexpr int kCentre = 60;

  Observation reset(std::uint64_t seed) override
  {
    std::mt19937_64 rng(seed);
    do
      bin_ = static_cast<int>(rng() % kStateBins);
    while (isGoal(bin_));
    ++resets_;
    return Observation(bin_);
  }

  StepResult step(int action) override
  {
    if (action == 1)
      bin_ = std::max(0, bin_ - kMove);
    else if (action == 2)
      bin_ = std::min(kStateBins - 1, bin_ + kMove);
    StepResult r;
    r.next_observation = Observation(bin_);
    if (isGoal(bin_))
    {
      r.terminated = true;
      r.reward = 100.0;
    }
    else
    {
      r.reward = stepReward(3.0 * (bin_ - kCentre));
    }
    ++steps_;
    return r;
  }

  Observation observe() const override { return Observation(bin_); }
  std::shared_ptr<const ObservationEncoder> encoder() const override { return betaBinEncoder(); }
  int actionCount() const override { return 3; }

  static bool isGoal(int bin) { return std::abs(bin - kCentre) <= kGoalHalfWidth; }
  /// The optimal action of a non-goal bin.
  static int optimalAction(int bin) { return bin < kCentre ? 2 : 1; }

  long long steps_ = 0;
  long long resets_ = 0;

private:
  int bin_ = 0;
};

/// The tiny task seen through rows that differ (the agent's general path): rows 0, 2, 4 hold the bin,
/// rows 1, 3 its mirror 120 - bin, row 5 the centre.
class TinyRowsEnvironment : public TinyEnvironment
{
public:
  Observation reset(std::uint64_t seed) override { return rows(TinyEnvironment::reset(seed)); }
  StepResult step(int action) override
  {
    StepResult r = TinyEnvironment::step(action);
    r.next_observation = rows(r.next_observation);
    return r;
  }
  Observation observe() const override { return rows(TinyEnvironment::observe()); }
  std::shared_ptr<const ObservationEncoder> encoder() const override { return encoder_; }
  static Observation rows(const Observation& bin)
  {
    const int b = bin[0];
    return Observation{ b, 120 - b, b, 120 - b, b, 60 };
  }

private:
  std::shared_ptr<const ObservationEncoder> encoder_ = std::make_shared<BinRowsEncoder>(kStateRows);
};

}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_TINY_ENVIRONMENT_H
