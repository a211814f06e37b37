// Portable, seeded random draws (the same numbers on every standard library, unlike std::*_distribution).
#ifndef SNAKE_DDQN_COMMON_RANDOM_UTILS_H
#define SNAKE_DDQN_COMMON_RANDOM_UTILS_H

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
/// SplitMix64 of `x`: derives independent seeds of the generators from one configured seed.
inline std::uint64_t splitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The seed of generator stream `stream` (1, 2, ...) of a run with seed `seed`.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream)
{
  return splitMix64(splitMix64(seed) ^ splitMix64(0xA5A5A5A5ULL + stream));
}

/// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// Uniform in [lo, hi).
inline double uniformReal(std::mt19937_64& rng, double lo, double hi)
{
  return lo + (hi - lo) * uniform01(rng);
}

/// Standard normal (Box-Muller from two uniform01 draws; the same numbers on every standard library).
inline double standardNormal(std::mt19937_64& rng)
{
  const double u1 = 1.0 - uniform01(rng);  // in (0, 1]: log(u1) is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

/// Uniform integer in [0, n), unbiased (rejection of the incomplete last block).
inline std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n)
{
  if (n == 0)
    throw std::invalid_argument("uniformIndex: empty range");
  const std::uint64_t limit = (~std::uint64_t{ 0 }) - ((~std::uint64_t{ 0 }) % n + 1) % n;
  std::uint64_t x = rng();
  while (x > limit)
    x = rng();
  return x % n;
}

/// The full state of a generator as text (operator<<), and back. fromText throws std::invalid_argument.
std::string rngToText(const std::mt19937_64& rng);
void rngFromText(const std::string& text, std::mt19937_64& rng);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_RANDOM_UTILS_H
