#include "snake_ddqn/rl/obstacles/obstacle_observation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/angles.h"

namespace snake_ddqn
{
std::vector<int> nearnessByBearing(const std::vector<double>& ranges, const RangeSensorConfig& sensor)
{
  if (static_cast<int>(ranges.size()) != sensor.rays)
    throw std::invalid_argument("nearnessByBearing: " + std::to_string(ranges.size()) + " ranges for a sensor of " +
                                std::to_string(sensor.rays) + " rays");
  std::vector<int> nearness(kStateBins, 0);
  const double increment = sensor.field_of_view / (sensor.rays - 1);
  for (int i = 0; i < sensor.rays; ++i)
  {
    const double range = ranges[static_cast<std::size_t>(i)];
    if (!(range < sensor.range_max))
      continue;  // no hit (+infinity or beyond range)
    const int bin = betaToBin(wrapDegrees(-sensor.field_of_view / 2 + i * increment));
    const int level = static_cast<int>(std::lround(kNearnessLevels * (1.0 - std::max(0.0, range) / sensor.range_max)));
    nearness[static_cast<std::size_t>(bin)] = std::max(nearness[static_cast<std::size_t>(bin)], level);
  }
  return nearness;
}

Observation obstacleObservation(int beta_bin, const std::vector<int>& nearness, const std::vector<int>& previous)
{
  if (nearness.size() != kStateBins || previous.size() != kStateBins)
    throw std::invalid_argument("obstacleObservation: expected two rows of " + std::to_string(kStateBins) + " codes");
  std::vector<ObservationCode> codes;
  codes.reserve(kObstacleObservationCodes);
  codes.push_back(static_cast<ObservationCode>(beta_bin));
  for (const std::vector<int>* row : { &nearness, &previous })
    for (int level : *row)
      codes.push_back(static_cast<ObservationCode>(level));
  return Observation(std::move(codes));
}

void ObstacleScanEncoder::encode(const ObservationCode* codes, float* out) const
{
  const auto goal = encodeBin(codes[0]);
  for (int r = 0; r < 3; ++r)
    std::copy(goal.begin(), goal.end(), out + static_cast<std::size_t>(r) * kStateBins);
  const ObservationCode* now = codes + 1;
  const ObservationCode* before = codes + 1 + kStateBins;
  for (int c = 0; c < kStateBins; ++c)
  {
    const float nearness = static_cast<float>(now[c]) / kNearnessLevels;
    out[3 * kStateBins + c] = nearness;
    out[4 * kStateBins + c] = nearness;
    out[5 * kStateBins + c] = static_cast<float>(before[c]) / kNearnessLevels;
  }
}

}  // namespace snake_ddqn
