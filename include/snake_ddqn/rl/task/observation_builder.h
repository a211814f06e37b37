// The task's observation made from what a robot can measure, without the simulator: the goal as the head
// sees it (beta, Eq. 8, and its distance), the range sensor's scan and the last action. SnakeTask feeds it
// from the Bullet world; a robot controller feeds it from a pose estimate and a goal, a camera from a
// detection's bearing and range, a planner from a lookahead point. The same inputs give the same codes.
//
// Worked example (observation history, SnakeTask::encoder): after reset with beta -10.1 deg at 2.000 m, an
// action of gait 1 that leaves beta -6.5 deg at 1.958 m gives {57, 57, 57, 68, 60, 64}: bin 57 (Eq. 10) in
// rows 0-2, 60 + round(4.2 cm / 5 mm) = 68, the action's code 60, 60 + round(3.6 deg / 1 deg) = 64.
#ifndef SNAKE_DDQN_RL_OBSERVATION_BUILDER_H
#define SNAKE_DDQN_RL_OBSERVATION_BUILDER_H

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "snake_ddqn/rl/task/observation.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
class Navigator;

/// The goal as the head sees it: beta, its bearing from the heading (Eq. 8) [deg] in [-180, 180], and its
/// distance [m].
struct GoalSighting
{
  double beta_deg = 0.0;
  double distance = 0.0;

  bool finite() const { return std::isfinite(beta_deg) && std::isfinite(distance); }
};

/// The sighting of the goal point `goal` from the head pose `head` (Eq. 8 and the straight-line distance).
GoalSighting sightGoal(const HeadPose& head, const PlanePoint& goal);
/// What beta is taken towards from `head`: the navigator's local goal (Navigator::localGoal, the plan's
/// lookahead point) with the planner on, `goal` itself without a navigator (nullptr). The one rule that
/// SnakeTask and RobotController both steer by. With the planner beta is rounded to kSteeringBetaQuantumDeg:
/// a plan starts along the head's heading and a recovery's point lies square to it, so beta is often 0 or
/// +-90 deg, edges of Eq. 10's bins, up to rounding; a yaw that differs in its last bits (a pose that came
/// through a quaternion) would otherwise put it in the other bin.
GoalSighting steeringSighting(const HeadPose& head, const PlanePoint& goal, const Navigator* navigator);
constexpr double kSteeringBetaQuantumDeg = 1e-9;  ///< [deg]

/// Camera sensing's age codes (observation paper: rows 3-5; obstacles: row 3): the age of the last bearing seen.
constexpr int kSeenNowCode = 0;             ///< the detection used now sees the goal
constexpr int kAgeColumnsPerAction = 4;     ///< last seen k actions ago: code 4 k (peaks 4 columns apart)
constexpr int kOldestAgeCode = 116;         ///< ... up to 29 actions ago; older ones read 116
constexpr int kNeverSeenCode = kStateBins - 1;  ///< not seen since the episode's reset: 120, rows 0-2 bin 60

/// Keeps what the observation needs of the steps before (the last beta and distance for observation history,
/// the last scan's nearness for observation obstacles, the last bearing seen and its age for camera sensing)
/// and makes the task's observation codes.
///
/// Camera sensing (goal_sensing camera, observation paper or obstacles; resetDetected/updateDetected). Among
/// obstacles: {bearing bin, age code, nearness now, nearness before} (obstacleCameraObservation, 8 input rows).
/// Observation paper: six codes, each row
/// encoded as Eq. 11 (BinRowsEncoder, name "paper_camera"). Rows 0-2: the bin (Eq. 10) of the last bearing
/// seen, the one of now when the goal is seen now; rows 3-5 its age: kSeenNowCode 0 when seen now,
/// kAgeColumnsPerAction x k (at most kOldestAgeCode) when last seen k actions ago, kNeverSeenCode 120 (rows 0-2
/// then bin 60, straight ahead) when not seen since the reset. Worked example: seen at -6.5 deg (bin 57), then
/// not seen for two actions: {57, 57, 57, 0, 0, 0}, {57, 57, 57, 4, 4, 4}, {57, 57, 57, 8, 8, 8}.
class ObservationBuilder
{
public:
  /// `observation` chooses the codes (TaskConfig::observation); `sensor` is the range sensor whose scans
  /// update() gets (used by observation obstacles); `sensing` camera takes resetDetected/updateDetected instead
  /// of reset/update (observation paper or obstacles: history throws std::invalid_argument, as the config does).
  ObservationBuilder(TaskObservation observation, const RangeSensorConfig& sensor,
                     GoalSensing sensing = GoalSensing::SIMULATOR);

  /// An episode's start: the goal as seen before the first action and, when the robot has a range sensor,
  /// its scan (nullptr: none; the nearness stays as it was, zero at first). Throws std::invalid_argument for
  /// a sighting that is not finite.
  void reset(const GoalSighting& goal, const std::vector<double>* ranges = nullptr);
  /// After action `action` (a gait index): the goal as seen now and the scan (nullptr: none). Throws
  /// std::invalid_argument for a sighting that is not finite (the caller keeps the last observation).
  void update(int action, const GoalSighting& goal, const std::vector<double>* ranges = nullptr);

  /// Camera sensing: an episode's start, `bearing_deg` the goal's bearing as the detection used now gives it
  /// [deg, positive left as beta], nullopt when it does not see the goal. Throws std::invalid_argument for a
  /// bearing that is not finite, or without camera sensing.
  void resetDetected(std::optional<double> bearing_deg, const std::vector<double>* ranges = nullptr);
  /// Camera sensing: after action `action`, as resetDetected.
  void updateDetected(int action, std::optional<double> bearing_deg, const std::vector<double>* ranges = nullptr);
  /// Camera sensing: actions since the goal was last seen (0: seen now); -1 when not seen since the reset.
  int actionsSinceSeen() const { return actions_since_seen_; }

  /// The observation of the last reset() or update().
  Observation observe() const;
  double beta() const { return beta_deg_; }     ///< [deg] of the last sighting (camera: the last bearing seen)
  double distance() const { return distance_; }  ///< [m] of the last sighting
  int betaBin() const { return bin_; }           ///< Eq. 10 of the last sighting
  /// True when the codes use the range sensor's scan (observation obstacles).
  bool needsRanges() const { return observation_ == TaskObservation::OBSTACLES; }
  /// The encoder of these codes (what a policy trained on them is loaded with).
  std::shared_ptr<const ObservationEncoder> encoder() const;

private:
  void readScan(const std::vector<double>* ranges);

  void requireSensing(GoalSensing sensing, const char* where) const;
  void readDetection(std::optional<double> bearing_deg, const char* where);

  TaskObservation observation_;
  RangeSensorConfig sensor_;
  GoalSensing sensing_;
  int actions_since_seen_ = -1;  ///< camera sensing
  double beta_deg_ = 0.0;
  double distance_ = 0.0;
  int bin_ = 0;
  Observation history_;          ///< observation history: the codes after the last update
  std::vector<int> nearness_;    ///< nearnessByBearing of the last scan
  std::vector<int> previous_nearness_;  ///< ... of the scan before
};

/// The encoder of observation `observation` with beta from `sensing` (SnakeTask::encoder,
/// ObservationBuilder::encoder): camera sensing's is BinRowsEncoder(6, "paper_camera") or, among obstacles,
/// ObstacleCameraEncoder ("obstacles_camera"), so that a policy trained on the simulator's beta is never loaded
/// for the camera's, nor the reverse. Throws std::invalid_argument for camera sensing with observation history.
std::shared_ptr<const ObservationEncoder> observationEncoder(TaskObservation observation,
                                                             GoalSensing sensing = GoalSensing::SIMULATOR);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_OBSERVATION_BUILDER_H
