#include "snake_ddqn/rl/task/state_encoding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
double computeBeta(double head_x, double head_y, double yaw_rad, double goal_x, double goal_y)
{
  const double theta_rad = std::atan2(goal_y - head_y, goal_x - head_x);  // Eq. 9, quadrant-correct
  const double beta_deg = (theta_rad - yaw_rad) * 180.0 / M_PI;             // Eq. 8
  return wrapDegrees(beta_deg);
}

int betaToBin(double beta_deg)
{
  if (!std::isfinite(beta_deg))
    throw std::invalid_argument("betaToBin: beta is not finite");
  const double i = std::floor(beta_deg / 3.0 + 60.0);  // Eq. 10
  if (i < 0.0)
    return 0;
  if (i > kStateBins - 1)
    return kStateBins - 1;
  return static_cast<int>(i);
}

std::array<float, kStateBins> encodeBin(int bin)
{
  if (bin < 0 || bin >= kStateBins)
    throw std::out_of_range("encodeBin: bin " + std::to_string(bin) + " outside 0.." +
                            std::to_string(kStateBins - 1));
  std::array<float, kStateBins> v{};
  static constexpr float kWeights[3] = { 1.0f, 0.75f, 0.5f };  // Eq. 11 at |j - i| = 0, 1, 2
  for (int d = -2; d <= 2; ++d)
  {
    const int j = bin + d;
    if (j >= 0 && j < kStateBins)
      v[j] = kWeights[std::abs(d)];
  }
  return v;
}

std::array<float, kStateRows * kStateBins> encodeState(int bin)
{
  const std::array<float, kStateBins> v = encodeBin(bin);
  std::array<float, kStateRows * kStateBins> state{};
  for (int r = 0; r < kStateRows; ++r)
    for (int j = 0; j < kStateBins; ++j)
      state[r * kStateBins + j] = v[j];
  return state;
}

double binCentreDegrees(int bin)
{
  // Centre of bin i of Eq. 10 (i = floor(beta / 3 + 60)), clamped to the beta range.
  return std::max(-180.0, std::min(180.0, 3.0 * (bin - 60) + 1.5));
}

void BetaBinEncoder::encode(const ObservationCode* codes, float* out) const
{
  const auto state = encodeState(codes[0]);
  std::copy(state.begin(), state.end(), out);
}

std::shared_ptr<const ObservationEncoder> betaBinEncoder()
{
  static const std::shared_ptr<const ObservationEncoder> encoder = std::make_shared<BetaBinEncoder>();
  return encoder;
}

BinRowsEncoder::BinRowsEncoder(int rows, std::string name) : rows_(rows), name_(std::move(name))
{
  if (rows < 1)
    throw std::invalid_argument("BinRowsEncoder: " + std::to_string(rows) + " rows < 1");
}

void BinRowsEncoder::encode(const ObservationCode* codes, float* out) const
{
  for (int r = 0; r < rows_; ++r)
  {
    const auto v = encodeBin(codes[r]);
    std::copy(v.begin(), v.end(), out + static_cast<std::size_t>(r) * kStateBins);
  }
}

double stepReward(double beta_deg, double scale)
{
  return -1.0 - std::abs(beta_deg / scale);  // Eq. 12, non-terminal
}

}  // namespace snake_ddqn
