#include "snake_ddqn/rl/task/observation_builder.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/rl/navigation/navigator.h"
#include "snake_ddqn/rl/obstacles/obstacle_observation.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
namespace
{
constexpr double kAdvancePerColumn = 0.005;  ///< observation history, row 3 [m]
constexpr double kTurnPerColumn = 1.0;       ///< observation history, row 5 [deg]
constexpr int kNoActionCode = 0;             ///< observation history, row 4 before the first step

int centredCode(double value, double per_column)
{
  const double code = std::round(kStateBins / 2 + value / per_column);
  return static_cast<int>(std::max(0.0, std::min(static_cast<double>(kStateBins - 1), code)));
}

int actionCode(int action)
{
  return kStateBins / 2 + 40 * (action - 1);  // 20, 60, 100
}

Observation historyObservation(int beta_bin, double advance, int action_code, double beta_change)
{
  return Observation({ beta_bin, beta_bin, beta_bin, centredCode(advance, kAdvancePerColumn), action_code,
                       centredCode(beta_change, kTurnPerColumn) });
}

void requireFinite(const GoalSighting& goal, const char* where)
{
  if (!goal.finite())
    throw std::invalid_argument(std::string("ObservationBuilder::") + where + ": the goal's beta (" +
                                std::to_string(goal.beta_deg) + " deg) or distance (" + std::to_string(goal.distance) +
                                " m) is not finite");
}
}  // namespace

GoalSighting sightGoal(const HeadPose& head, const PlanePoint& goal)
{
  return GoalSighting{ computeBeta(head.x, head.y, head.yaw, goal.x, goal.y),
                       std::hypot(goal.x - head.x, goal.y - head.y) };
}

GoalSighting steeringSighting(const HeadPose& head, const PlanePoint& goal, const Navigator* navigator)
{
  if (!navigator)
    return sightGoal(head, goal);
  GoalSighting sighting = sightGoal(head, navigator->localGoal());
  sighting.beta_deg = std::round(sighting.beta_deg / kSteeringBetaQuantumDeg) * kSteeringBetaQuantumDeg;
  return sighting;
}

ObservationBuilder::ObservationBuilder(TaskObservation observation, const RangeSensorConfig& sensor,
                                       GoalSensing sensing)
  : observation_(observation)
  , sensor_(sensor)
  , sensing_(sensing)
  , bin_(kStateBins / 2)
  , nearness_(kStateBins, 0)
  , previous_nearness_(kStateBins, 0)
{
  if (sensing_ == GoalSensing::CAMERA && observation_ == TaskObservation::HISTORY)
    throw std::invalid_argument("ObservationBuilder: camera sensing with observation history: only observations "
                                "paper and obstacles have rows for it");
}

void ObservationBuilder::requireSensing(GoalSensing sensing, const char* where) const
{
  if (sensing_ != sensing)
    throw std::invalid_argument(std::string("ObservationBuilder::") + where + ": the builder's goal sensing is " +
                                goalSensingName(sensing_));
}

void ObservationBuilder::resetDetected(std::optional<double> bearing_deg, const std::vector<double>* ranges)
{
  requireSensing(GoalSensing::CAMERA, "resetDetected");
  actions_since_seen_ = -1;
  beta_deg_ = 0.0;
  bin_ = betaToBin(0.0);
  distance_ = 0.0;
  readDetection(bearing_deg, "resetDetected");
  readScan(ranges);
  previous_nearness_ = nearness_;
}

void ObservationBuilder::updateDetected(int, std::optional<double> bearing_deg, const std::vector<double>* ranges)
{
  requireSensing(GoalSensing::CAMERA, "updateDetected");
  if (actions_since_seen_ >= 0)
    ++actions_since_seen_;
  readDetection(bearing_deg, "updateDetected");
  previous_nearness_ = nearness_;
  readScan(ranges);
}

void ObservationBuilder::readDetection(std::optional<double> bearing_deg, const char* where)
{
  if (!bearing_deg)
    return;
  if (!std::isfinite(*bearing_deg))
    throw std::invalid_argument(std::string("ObservationBuilder::") + where + ": the detected bearing (" +
                                std::to_string(*bearing_deg) + " deg) is not finite");
  beta_deg_ = wrapDegrees(*bearing_deg);
  bin_ = betaToBin(beta_deg_);
  actions_since_seen_ = 0;
}

void ObservationBuilder::reset(const GoalSighting& goal, const std::vector<double>* ranges)
{
  requireSensing(GoalSensing::SIMULATOR, "reset");
  requireFinite(goal, "reset");
  beta_deg_ = goal.beta_deg;
  bin_ = betaToBin(beta_deg_);
  distance_ = goal.distance;
  history_ = historyObservation(bin_, 0.0, kNoActionCode, 0.0);
  readScan(ranges);
  previous_nearness_ = nearness_;
}

void ObservationBuilder::update(int action, const GoalSighting& goal, const std::vector<double>* ranges)
{
  requireSensing(GoalSensing::SIMULATOR, "update");
  requireFinite(goal, "update");
  const int bin = betaToBin(goal.beta_deg);
  history_ = historyObservation(bin, distance_ - goal.distance, actionCode(action),
                                wrapDegrees(goal.beta_deg - beta_deg_));
  beta_deg_ = goal.beta_deg;
  bin_ = bin;
  distance_ = goal.distance;
  previous_nearness_ = nearness_;
  readScan(ranges);
}

void ObservationBuilder::readScan(const std::vector<double>* ranges)
{
  if (ranges)
    nearness_ = nearnessByBearing(*ranges, sensor_);
}

Observation ObservationBuilder::observe() const
{
  if (sensing_ == GoalSensing::CAMERA)
  {
    const int age = actions_since_seen_ < 0
                        ? kNeverSeenCode
                        : std::min(kOldestAgeCode, kSeenNowCode + kAgeColumnsPerAction * actions_since_seen_);
    if (observation_ == TaskObservation::OBSTACLES)
      return obstacleCameraObservation(bin_, age, nearness_, previous_nearness_);
    return Observation({ bin_, bin_, bin_, age, age, age });
  }
  switch (observation_)
  {
    case TaskObservation::HISTORY:
      return history_;
    case TaskObservation::OBSTACLES:
      return obstacleObservation(bin_, nearness_, previous_nearness_);
    case TaskObservation::PAPER:
      break;
  }
  return Observation(bin_);
}

std::shared_ptr<const ObservationEncoder> ObservationBuilder::encoder() const
{
  return observationEncoder(observation_, sensing_);
}

std::shared_ptr<const ObservationEncoder> observationEncoder(TaskObservation observation, GoalSensing sensing)
{
  static const std::shared_ptr<const ObservationEncoder> paper_camera =
      std::make_shared<BinRowsEncoder>(kStateRows, "paper_camera");
  static const std::shared_ptr<const ObservationEncoder> obstacles_camera = std::make_shared<ObstacleCameraEncoder>();
  if (sensing == GoalSensing::CAMERA)
  {
    if (observation == TaskObservation::HISTORY)
      throw std::invalid_argument("observationEncoder: camera sensing with observation history: only observations "
                                  "paper and obstacles have rows for it");
    return observation == TaskObservation::OBSTACLES ? obstacles_camera : paper_camera;
  }
  static const std::shared_ptr<const ObservationEncoder> history =
      std::make_shared<BinRowsEncoder>(kStateRows, taskObservationName(TaskObservation::HISTORY));
  static const std::shared_ptr<const ObservationEncoder> obstacles = std::make_shared<ObstacleScanEncoder>();
  switch (observation)
  {
    case TaskObservation::HISTORY:
      return history;
    case TaskObservation::OBSTACLES:
      return obstacles;
    case TaskObservation::PAPER:
      break;
  }
  return betaBinEncoder();
}

}  // namespace snake_ddqn
