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

namespace
{
Observation scanObservation(const std::vector<int>& goal_codes, const std::vector<int>& nearness,
                            const std::vector<int>& previous, const char* where)
{
  if (nearness.size() != kStateBins || previous.size() != kStateBins)
    throw std::invalid_argument(std::string(where) + ": expected two rows of " + std::to_string(kStateBins) +
                                " codes");
  std::vector<ObservationCode> codes;
  codes.reserve(goal_codes.size() + 2 * kStateBins);
  for (int code : goal_codes)
    codes.push_back(static_cast<ObservationCode>(code));
  for (const std::vector<int>* row : { &nearness, &previous })
    for (int level : *row)
      codes.push_back(static_cast<ObservationCode>(level));
  return Observation(std::move(codes));
}

void encodeNearness(const ObservationCode* codes, float* row)
{
  for (int c = 0; c < kStateBins; ++c)
    row[c] = static_cast<float>(codes[c]) / kNearnessLevels;
}

void encodeBinRow(ObservationCode code, float* row)
{
  const auto values = encodeBin(code);
  std::copy(values.begin(), values.end(), row);
}
}  // namespace

Observation obstacleObservation(int beta_bin, const std::vector<int>& nearness, const std::vector<int>& previous)
{
  return scanObservation({ beta_bin }, nearness, previous, "obstacleObservation");
}

Observation obstacleCameraObservation(int bearing_bin, int age_code, const std::vector<int>& nearness,
                                      const std::vector<int>& previous)
{
  return scanObservation({ bearing_bin, age_code }, nearness, previous, "obstacleCameraObservation");
}

void ObstacleScanEncoder::encode(const ObservationCode* codes, float* out) const
{
  const auto row = [out](int r) { return out + static_cast<std::size_t>(r) * kStateBins; };
  for (int r = 0; r < 3; ++r)
    encodeBinRow(codes[0], row(r));
  const ObservationCode* now = codes + 1;
  encodeNearness(now, row(3));
  encodeNearness(now, row(4));
  encodeNearness(now + kStateBins, row(5));
}

void ObstacleCameraEncoder::encode(const ObservationCode* codes, float* out) const
{
  const auto row = [out](int r) { return out + static_cast<std::size_t>(r) * kStateBins; };
  for (int r : { 0, 1, 2, 4 })
    encodeBinRow(codes[0], row(r));
  encodeBinRow(codes[1], row(3));
  const ObservationCode* now = codes + 2;
  encodeNearness(now, row(5));
  encodeNearness(now, row(6));
  encodeNearness(now + kStateBins, row(7));
}

}  // namespace snake_ddqn
