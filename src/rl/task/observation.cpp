#include "snake_ddqn/rl/task/observation.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
namespace
{
ObservationCode checkedCode(int code)
{
  if (code < std::numeric_limits<ObservationCode>::min() || code > std::numeric_limits<ObservationCode>::max())
    throw std::out_of_range("Observation: code " + std::to_string(code) + " does not fit 16 bits");
  return static_cast<ObservationCode>(code);
}
}  // namespace

Observation::Observation(int code) : codes_{ checkedCode(code) } {}

Observation::Observation(std::initializer_list<int> codes)
{
  codes_.reserve(codes.size());
  for (const int code : codes)
    codes_.push_back(checkedCode(code));
}

bool ObservationEncoder::valid(const ObservationCode* codes, int count) const
{
  if (count != codeCount())
    return false;
  const int range = codeRange();
  for (int i = 0; i < count; ++i)
    if (codes[i] < 0 || codes[i] >= range)
      return false;
  return true;
}

std::vector<float> ObservationEncoder::input(const Observation& observation) const
{
  if (!valid(observation))
    throw std::out_of_range("ObservationEncoder: an observation of " + std::to_string(observation.size()) +
                            " codes, expected " + std::to_string(codeCount()) + " codes in 0.." +
                            std::to_string(codeRange() - 1));
  std::vector<float> out(static_cast<std::size_t>(rows()) * static_cast<std::size_t>(columns()));
  encode(observation.data(), out.data());
  return out;
}

}  // namespace snake_ddqn
