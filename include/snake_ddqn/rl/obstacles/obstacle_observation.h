// The state of the obstacle task: the paper's goal encoding (Eq. 10-11) on rows 0-2 of the 6 x 121 input and
// the range sensor's scan by bearing on rows 3-5, column for column the same bearings as beta's bins.
//
// Worked example: beta = -6.5 deg (bin 57, Eq. 10); a sensor of 121 rays all around (3 deg apart, ray i at
// bearing -180 + 3 i deg, range_max 2 m) sees a thin post 0.5 m straight ahead with ray 60 only (bearing 0:
// bin 60), nothing else; one step earlier it saw it 0.7 m ahead, also with ray 60. Nearness =
// round(20 (1 - r / 2 m)): 15 now, 13 before, at bin 60; 0 elsewhere. The observation is 243 codes: {57, the
// 121 nearness codes of now, the 121 of the step before}; the input holds V^57 in rows 0-2 (1 at column 57,
// 0.75 at 56 and 58, 0.5 at 55 and 59), nearness / 20 in rows 3 and 4 (0.75 at column 60) and the step
// before's in row 5 (0.65 at column 60). The convolution's 2 x 2 kernel with stride 2 sees rows 2 and 3
// together: the goal's bearing next to the obstacles at the same bearings.
#ifndef SNAKE_DDQN_RL_OBSTACLE_OBSERVATION_H
#define SNAKE_DDQN_RL_OBSTACLE_OBSERVATION_H

#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/rl/task/observation.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// Nearness codes: 0 = nothing within range_max, kNearnessLevels = touching the nose.
constexpr int kNearnessLevels = 20;
/// Codes of the obstacle observation: the beta bin, then kStateBins nearness codes of this step and
/// kStateBins of the step before.
constexpr int kObstacleObservationCodes = 1 + 2 * kStateBins;

/// The scan's nearness per bearing bin: bin c = betaToBin(bearing of the ray relative to the heading) holds
/// the largest round(kNearnessLevels (1 - range / range_max)) of its rays; bins without a ray, or whose rays
/// see nothing, hold 0. `ranges` as SnakeWorld::rangeScan gives them (+infinity: no hit). Throws
/// std::invalid_argument when their count is not sensor.rays.
std::vector<int> nearnessByBearing(const std::vector<double>& ranges, const RangeSensorConfig& sensor);

/// The observation of beta bin `beta_bin` and two nearness rows (kStateBins codes each).
Observation obstacleObservation(int beta_bin, const std::vector<int>& nearness, const std::vector<int>& previous);

/// Rows 0-2: V^(beta bin) (Eq. 11); rows 3-4: this step's nearness / kNearnessLevels per column; row 5 the
/// step before's. Name "obstacles".
class ObstacleScanEncoder : public ObservationEncoder
{
public:
  int codeCount() const override { return kObstacleObservationCodes; }
  int codeRange() const override { return kStateBins; }
  int rows() const override { return kStateRows; }
  int columns() const override { return kStateBins; }
  void encode(const ObservationCode* codes, float* out) const override;
  std::string name() const override { return "obstacles"; }
};

/// Codes of the obstacle observation with camera sensing: the bin of the last bearing seen, its age code
/// (ObservationBuilder: 0 seen now, 4 per action since, 120 never seen), then the two nearness rows.
constexpr int kObstacleCameraObservationCodes = 2 + 2 * kStateBins;
/// Its input rows: two more than the paper's six, because camera sensing needs a row for the age and the
/// obstacle observation already uses all six.
constexpr int kObstacleCameraRows = 8;

/// The observation of the last bearing seen (`bearing_bin`, Eq. 10), its age code and two nearness rows.
Observation obstacleCameraObservation(int bearing_bin, int age_code, const std::vector<int>& nearness,
                                      const std::vector<int>& previous);

/// The 8 x 121 input of camera sensing among obstacles: rows 0-2 V^(bearing bin) (Eq. 11), row 3 V^(age code),
/// row 4 V^(bearing bin) again, rows 5-6 this step's nearness / kNearnessLevels, row 7 the step before's. The
/// convolution's 2 x 2 kernel, stride 2, sees rows 2-3 (the bearing next to its age, as paper_camera's), rows
/// 4-5 (the bearing next to the obstacles at the same bearings, as "obstacles"' rows 2-3) and rows 6-7 (the
/// scan now next to the one before, as "obstacles"' rows 4-5). Name "obstacles_camera".
class ObstacleCameraEncoder : public ObservationEncoder
{
public:
  int codeCount() const override { return kObstacleCameraObservationCodes; }
  int codeRange() const override { return kStateBins; }
  int rows() const override { return kObstacleCameraRows; }
  int columns() const override { return kStateBins; }
  void encode(const ObservationCode* codes, float* out) const override;
  std::string name() const override { return "obstacles_camera"; }
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_OBSTACLE_OBSERVATION_H
