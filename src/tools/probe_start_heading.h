// The start heading that snake_probe --seed S draws, shared with the gait tests that survey those starts.
#ifndef SNAKE_DDQN_TOOLS_PROBE_START_HEADING_H
#define SNAKE_DDQN_TOOLS_PROBE_START_HEADING_H

#include <cmath>
#include <random>

namespace snake_ddqn
{
/// Heading [rad] in [-pi, pi) drawn from `seed` (std::uniform_real_distribution: the figures quoted for
/// snake_probe --seed come from this draw, so it stays as it is).
inline double probeStartHeading(unsigned long long seed)
{
  std::mt19937_64 rng(seed);
  return std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
}
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TOOLS_PROBE_START_HEADING_H
