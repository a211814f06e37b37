// Helpers shared by the benchmark programs (src/tools/bench_*.cpp): a stand-alone gait (so the bare
// Bullet loop and the project's SnakeWorld can be driven by exactly the same joint targets), clocks, medians,
// resident memory and the result lines that scripts/bench.sh parses. Standard C++ only: the bare Bullet
// benchmark includes it and must not depend on any project code.
#ifndef SNAKE_DDQN_TOOLS_BENCH_COMMON_H
#define SNAKE_DDQN_TOOLS_BENCH_COMMON_H

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace snake_ddqn
{
namespace bench
{
/// One serpenoid wave: offset + amplitude * sin(2 pi f t + k * phase_lag), angles [rad].
struct Wave
{
  double amplitude = 0.0;
  double offset = 0.0;
  double phase_lag = 0.0;
};

/// The three gaits of config/gaits.yaml (action order) and the body's joint layout.
struct GaitTable
{
  double frequency = 1.0;        ///< [Hz]
  double action_duration = 1.0;  ///< [s]
  double transition_time = 0.5;  ///< [s]
  Wave pitch[3];
  Wave yaw[3];
  int joints = 10;
  bool first_joint_is_pitch = true;
};

/// A gait driver independent of the project's GaitGenerator: on a switch the wave parameters blend linearly
/// from where they are to the new gait over transition_time. The bare Bullet loop, the SnakeWorld benchmark
/// and scripts/bench_pybullet.py compute the same targets with it (same formula, same order of operations).
class BenchGait
{
public:
  explicit BenchGait(const GaitTable& table) : table_(table) {}

  /// Starts gait `g` (0..2) at time `t` [s].
  void select(int g, double t)
  {
    Wave p, y;
    blended(t, p, y);
    from_pitch_ = p;
    from_yaw_ = y;
    to_pitch_ = table_.pitch[g];
    to_yaw_ = table_.yaw[g];
    if (!started_)
    {
      from_pitch_.phase_lag = to_pitch_.phase_lag;
      from_yaw_.phase_lag = to_yaw_.phase_lag;
      started_ = true;
    }
    switch_time_ = t;
  }

  /// Commanded angles [rad] at time `t` [s] into `angles` (size joints).
  void command(double t, std::vector<double>& angles) const
  {
    angles.resize(static_cast<std::size_t>(table_.joints));
    Wave p, y;
    blended(t, p, y);
    const double phase = 2.0 * M_PI * table_.frequency * t;
    for (int k = 0; k < table_.joints; ++k)
    {
      const bool is_pitch = ((k % 2) == 0) == table_.first_joint_is_pitch;
      const Wave& w = is_pitch ? p : y;
      angles[static_cast<std::size_t>(k)] = w.offset + w.amplitude * std::sin(phase + (k / 2) * w.phase_lag);
    }
  }

private:
  void blended(double t, Wave& p, Wave& y) const
  {
    double s = 1.0;
    if (table_.transition_time > 0.0)
      s = std::min(1.0, std::max(0.0, (t - switch_time_) / table_.transition_time));
    auto mix = [s](const Wave& a, const Wave& b) {
      Wave w;
      w.amplitude = a.amplitude + s * (b.amplitude - a.amplitude);
      w.offset = a.offset + s * (b.offset - a.offset);
      w.phase_lag = a.phase_lag + s * (b.phase_lag - a.phase_lag);
      return w;
    };
    p = mix(from_pitch_, to_pitch_);
    y = mix(from_yaw_, to_yaw_);
  }

  GaitTable table_;
  Wave from_pitch_, from_yaw_, to_pitch_, to_yaw_;
  double switch_time_ = 0.0;
  bool started_ = false;
};

/// The gait of benchmark action `i` (0..2): a fixed pseudo-random sequence (splitmix64 of i), the same in
/// C++ and in scripts/bench_pybullet.py.
inline int gaitOfAction(std::uint64_t i)
{
  std::uint64_t z = i + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<int>(z % 3);
}

/// Wall-clock time [s] (monotonic).
inline double wallSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of the calling thread [s]: insensitive to other processes on a shared machine.
inline double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of the whole process (all threads) [s].
inline double processCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline double median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A field of /proc/self/status in kB (e.g. "VmRSS", "VmHWM"); -1 if absent.
inline long procStatusKb(const std::string& field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, field.size() + 1, field + ":") == 0)
    {
      std::istringstream fields(line.substr(field.size() + 1));
      long kb = -1;
      fields >> kb;
      return kb;
    }
  }
  return -1;
}

/// One figure for scripts/bench.sh: "RESULT <key> <value> <unit>". Keys are unique per program.
inline void printResult(const std::string& key, double value, const std::string& unit)
{
  std::printf("RESULT %s %.17g %s\n", key.c_str(), value, unit.c_str());
  std::fflush(stdout);
}

}  // namespace bench
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TOOLS_BENCH_COMMON_H
