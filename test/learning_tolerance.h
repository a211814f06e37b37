// How closely two runs of one seed agree in the learning's floating-point values (a loss, a Q-value, their means
// over an episode) when libtorch's kernels differ: another CPU, or an OPENBLAS_CORETYPE or ATEN_CPU_CAPABILITY in
// one process's environment and not in the other's (a job run over SSH does not inherit the caller's). Everything
// else a training logs (actions, rewards, epsilon, steps) is the same text. Measured under every kernel one AMD
// Zen 4 can run: at most 7.7e-6 apart after 200 gradient steps, 3.4% of this tolerance (docs/reproducibility.md).
#ifndef SNAKE_DDQN_TEST_LEARNING_TOLERANCE_H
#define SNAKE_DDQN_TEST_LEARNING_TOLERANCE_H

#include <algorithm>
#include <cmath>

namespace snake_ddqn
{
namespace test
{
/// Relative tolerance of the learning's values, and the absolute floor for values near zero.
constexpr double kLearningRelativeTolerance = 4e-5;
constexpr double kLearningAbsoluteTolerance = 1e-6;

/// The largest difference allowed between the learning's values `a` and `b`.
inline double learningTolerance(double a, double b)
{
  return std::max(kLearningAbsoluteTolerance, kLearningRelativeTolerance * std::max(std::fabs(a), std::fabs(b)));
}
}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_LEARNING_TOLERANCE_H
