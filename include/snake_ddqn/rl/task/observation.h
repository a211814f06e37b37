// What a task observes and how the network sees it: an Observation is a few small integer codes the task
// defines; the task's ObservationEncoder turns them into the rows x columns network input (Fig. 6).
//
// Worked example, the paper's task (BetaBinEncoder, state_encoding.h): beta = -6.5 deg gives the bin
// i = floor(-6.5 / 3 + 60) = 57 (Eq. 10), so the observation is the one code {57}. The encoder writes
// V^57 (Eq. 11: 1 at column 57, 0.75 at 56 and 58, 0.5 at 55 and 59, 0 elsewhere) into each of the 6 rows
// of the 6 x 121 input. Every row is the same function of the one code, so rowReplicatedCodes() = 121:
// the agent then encodes the 121 possible inputs once and runs the convolution on one row only.
// A task whose rows differ (say, row 0 the goal direction and rows 1..5 obstacle ranges by bearing) has
// more codes per observation and rowReplicatedCodes() = 0: the agent encodes every sampled observation.
#ifndef SNAKE_DDQN_RL_OBSERVATION_H
#define SNAKE_DDQN_RL_OBSERVATION_H

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace snake_ddqn
{
/// One code of an observation; replay stores observations as these (2 bytes each).
using ObservationCode = std::int16_t;

/// An observation: the codes a task defines, in the task's order (the paper's task: one code, the beta bin).
class Observation
{
public:
  Observation() = default;
  /// An observation of one code, e.g. a state bin. Throws std::out_of_range outside ObservationCode's range.
  explicit Observation(int code);
  /// Throws std::out_of_range for a code outside ObservationCode's range.
  Observation(std::initializer_list<int> codes);
  explicit Observation(std::vector<ObservationCode> codes) : codes_(std::move(codes)) {}
  /// From `count` codes at `codes` (e.g. a replay slot).
  Observation(const ObservationCode* codes, int count) : codes_(codes, codes + count) {}

  int size() const { return static_cast<int>(codes_.size()); }
  const ObservationCode* data() const { return codes_.data(); }
  ObservationCode operator[](int i) const { return codes_[static_cast<std::size_t>(i)]; }
  const std::vector<ObservationCode>& codes() const { return codes_; }
  bool operator==(const Observation& o) const { return codes_ == o.codes_; }
  bool operator!=(const Observation& o) const { return codes_ != o.codes_; }

private:
  std::vector<ObservationCode> codes_;
};

/// Turns a task's observations into the network input, row-major rows() x columns() floats. Stateless and
/// thread-safe (shared between an environment, an agent and a policy).
class ObservationEncoder
{
public:
  virtual ~ObservationEncoder() = default;
  /// Codes per observation, >= 1.
  virtual int codeCount() const = 0;
  /// Every code lies in 0..codeRange()-1.
  virtual int codeRange() const = 0;
  virtual int rows() const = 0;
  virtual int columns() const = 0;
  /// Writes the input of the codeCount() codes at `codes` into `out` (rows() * columns() floats). The codes
  /// are valid() (the caller checks).
  virtual void encode(const ObservationCode* codes, float* out) const = 0;
  /// N > 0 when codeCount() is 1, codeRange() is N and every row of encode() is the same: the agent's fast
  /// path (one convolution row, Q-values cached per code). 0 when rows differ.
  virtual int rowReplicatedCodes() const { return 0; }
  /// What the codes mean, e.g. "paper" (TaskConfig::observation). Stored in checkpoints: a policy is only
  /// loaded for the observation it was trained on (the input's shape alone cannot tell them apart).
  virtual std::string name() const = 0;

  /// True when `count` codes at `codes` are codeCount() codes in 0..codeRange()-1.
  bool valid(const ObservationCode* codes, int count) const;
  bool valid(const Observation& observation) const { return valid(observation.data(), observation.size()); }
  /// The input of `observation`, rows() * columns() floats. Throws std::out_of_range when it is not valid().
  std::vector<float> input(const Observation& observation) const;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_OBSERVATION_H
