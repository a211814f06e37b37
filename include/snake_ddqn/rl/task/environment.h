// The reinforcement-learning environment interface: the snake task and small test environments implement it.
#ifndef SNAKE_DDQN_RL_ENVIRONMENT_H
#define SNAKE_DDQN_RL_ENVIRONMENT_H

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/navigator.h"
#include "snake_ddqn/rl/task/goal_sensing.h"
#include "snake_ddqn/rl/task/observation.h"
#include "snake_ddqn/sim/obstacle.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// Observations are the task's codes (observation.h); the agent encodes them into its network input, so
/// transitions are stored as codes.
struct StepResult
{
  Observation next_observation;  ///< the observed next state
  double reward = 0.0;
  bool terminated = false;  ///< reached a terminal state: no bootstrap in the target
  bool truncated = false;   ///< stopped by the step limit: the target still bootstraps
  bool failed = false;      ///< the simulation blew up; the episode ends and is reported
  bool collided = false;    ///< a link touched an obstacle during the step
  bool ended_by_contact = false;  ///< terminated because of that contact (TaskConfig::terminate_on_contact): not the goal
};

/// A range sensor's reading (SnakeWorld::rangeScan) with the geometry of its rays.
struct RangeReading
{
  RangeSensorConfig sensor;
  std::vector<double> ranges;  ///< per ray [m], +infinity: nothing within sensor.range_max
};

/// The goal as camera sensing gives it to the observation (goal_sensing camera): what a baseline on the same
/// footing steers by.
struct SensedGoal
{
  std::optional<double> beta_deg;  ///< the last bearing the detections delivered [deg]; unset: not seen yet
  int actions_since_seen = -1;     ///< 0: seen now; -1: not seen since the reset
};

/// What an environment can tell beyond its observation, for reports and baseline policies; each field is
/// empty when the environment does not know it.
struct EnvironmentInfo
{
  std::optional<double> sim_time;       ///< simulated time since the last reset [s]
  /// The bearing beta = theta - yaw [deg] in [-180, 180] of the goal, or with the planner of the local goal
  /// (what the task's beta and reward are taken towards, and what the baselines steer by).
  std::optional<double> beta_deg;
  std::optional<double> goal_distance;  ///< head to goal [m]
  std::optional<TerrainConfig> terrain; ///< the ground of the running episode
  std::optional<RangeReading> ranges;   ///< the head's range sensor now (tasks with obstacles)
  std::optional<PlanePoint> local_goal;  ///< with the planner: the point beta is taken towards [m]
  std::optional<NavigationCounts> navigation;  ///< with the planner: its counts since the episode's start
  std::optional<SensedGoal> sensed_goal;  ///< with camera sensing: the goal as the observation has it
};

class Environment
{
public:
  virtual ~Environment() = default;
  /// Starts an episode whose randomness comes from `seed`; returns the first observation.
  virtual Observation reset(std::uint64_t seed) = 0;
  virtual StepResult step(int action) = 0;
  virtual Observation observe() const = 0;
  /// The encoder of this environment's observations (the network input's shape comes from it).
  virtual std::shared_ptr<const ObservationEncoder> encoder() const = 0;
  virtual int actionCount() const = 0;
  /// Optional information about the current state (nothing by default).
  virtual EnvironmentInfo info() const { return {}; }
  /// Where the observation's goal comes from: a baseline acting here on the policy's footing (the trainer's
  /// demonstrator) steers by the camera's goal (info().sensed_goal) when it is CAMERA.
  virtual GoalSensing goalSensing() const { return GoalSensing::SIMULATOR; }
  /// True if reset(seed) followed by the same actions reproduces the same step results bit for bit, whatever
  /// ran before. The trainer's overlapped loop needs it to redo a step it started with a speculative action.
  virtual bool deterministicReplay() const { return false; }
  /// What the observation is sensed with beyond its encoder, as YAML text: what a policy trained here records
  /// and is loaded only with (loadGreedyPolicy, Trainer::resume). "" when nothing needs recording.
  virtual std::string sensingRecord() const { return ""; }
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_ENVIRONMENT_H
