// The trained policy driving a snake robot, without a simulator: head poses (and range scans) in, joint
// targets out, one decision per action at the gait phase the policy was trained at. ROS-free: the
// snake_controller node feeds it from topics and TF; a test feeds it from a SnakeWorld.
//
// Timing: the gait clock starts at start()'s stamp T0 and runs in physics steps of dt = time_step; the
// command of tick(now) is the gait at t = k dt, k = round((now - T0) / dt), with the command's rate over the
// coming step as feed-forward velocity (what SnakeSimulator::executeAction applies). Decision m is due at
// k = m * steps_per_action and reads the pose stamped T0 + k dt (the pose buffer), as SnakeTask reads the
// head at the end of an action. A pose that arrives late (latency) switches the gait late, at the tick it
// arrives; the next decision stays on the grid. Fed every step in lockstep, an episode is SnakeTask's.
//
// With the planner (setNavigation, a run's navigation.enabled) each decision first puts its scan into a
// Navigator (the map, the plan) and beta is taken towards the plan's lookahead point, as SnakeTask does
// (steeringSighting); the goal, its tolerance and the distance stay the goal's.
#ifndef SNAKE_DDQN_RL_ROBOT_ROBOT_CONTROLLER_H
#define SNAKE_DDQN_RL_ROBOT_ROBOT_CONTROLLER_H

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/rl/navigation/navigator.h"
#include "snake_ddqn/rl/robot/joint_command.h"
#include "snake_ddqn/rl/robot/pose_buffer.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/observation_builder.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/sim/snake_config.h"

namespace snake_ddqn
{
struct RobotControllerConfig
{
  /// The goal is reached when the head is this close at a decision [m]; not below the task's goal_radius
  /// (the policy never learned to come closer); 0 = the task's goal_radius.
  double goal_tolerance = 0.0;
  int max_actions = 100;       ///< decisions per goal; then it is aborted [1]
  double pose_timeout = 0.5;   ///< the newest pose older than this holds the targets and aborts the goal [s]
  double pose_max_gap = 0.1;   ///< poses at most this far apart are interpolated between [s]
  double scan_max_age = 0.2;   ///< a decision's scan is the newest one at most this much older than its pose [s]
  /// position 0 = the snake's joint_limit. The speed [rad/s] is above the 6.34 rad/s that the gaits and their
  /// switches at the action boundary command (measured over every pair of gaits), so the trained behaviour
  /// passes unchanged; a robot with slower servos sets its own (each command it cuts is counted).
  JointLimits limits{ 0.0, 10.0 };
  /// The policy reads the scan from EnvironmentInfo::ranges (the reactive avoider), not only through the
  /// observation (observation obstacles reads it either way).
  bool scan_for_policy = false;
};

/// Throws ConfigError naming the setting, its value and what was expected (tolerance under the task's
/// goal_radius among them; a task of goal_sensing camera: the controller steers by a pose estimate and a goal).
void validateRobotControllerConfig(const RobotControllerConfig& config, const TaskConfig& task);

enum class ControllerState
{
  IDLE,       ///< no goal yet: targets held straight
  ACTIVE,     ///< driving towards the goal
  SUCCEEDED,  ///< the head came within goal_tolerance: held
  ABORTED,    ///< max_actions, a stale pose, or the physics of the robot went wrong: held
  STOPPED     ///< stop(): cancel, preempt, ~stop, emergency stop: held
};
const char* controllerStateName(ControllerState state);

struct ControllerStatus
{
  ControllerState state = ControllerState::IDLE;
  std::string reason;          ///< why it holds ("" while active)
  int actions = 0;             ///< decisions taken for this goal
  int late_decisions = 0;      ///< decisions whose pose arrived after their tick
  int missed_decisions = 0;    ///< decisions skipped: their pose never came within an action
  int limited_commands = 0;    ///< commands a joint or speed limit cut
  int last_action = -1;        ///< gait index of the last decision (-1: none)
  double beta_deg = 0.0;       ///< at the last decision [deg]
  double distance = 0.0;       ///< head to goal at the last decision [m]
  double last_decision_stamp = 0.0;  ///< the pose stamp the last decision read [s]
  /// With the planner: where the last decision took beta towards [m] (the plan's lookahead point, a
  /// recovery's point, or the goal itself) and the navigator's counts for this goal.
  std::optional<PlanePoint> local_goal;
  std::optional<NavigationCounts> navigation;
};

class RobotController
{
public:
  /// `policy` chooses the gait (its observation: task.observation); it must outlive the controller. Throws
  /// ConfigError (validateRobotControllerConfig, and a joint map whose size is not the snake's joints).
  RobotController(const SnakeConfig& snake, const GaitConfig& gaits, const TaskConfig& task, Policy& policy,
                  RobotControllerConfig config, std::vector<JointMapping> joints);

  /// From the next start() on, with navigation.enabled: each decision puts its scan into a Navigator (reset
  /// at the goal's first decision) and takes beta towards the plan's lookahead point (SnakeTask's rule,
  /// steeringSighting), so the scan is needed (usesRanges()); disabled: none, the controller as without.
  /// Throws ConfigError for a config that the navigation's validate() refuses.
  void setNavigation(const NavigationConfig& navigation);
  /// The map and plan of the running (or last) goal; nullptr without the planner.
  const Navigator* navigator() const { return navigator_.get(); }

  /// A head pose in the goal's frame. Returns false for one PoseBuffer::add refuses.
  bool addPose(const StampedPose& pose);
  /// A range scan [m] per ray (task.range_sensor's rays) measured at `stamp` [s]; used when the policy's
  /// observation or the avoider reads ranges.
  void addScan(double stamp, const std::vector<double>& ranges);
  /// A new goal [m] (replacing any other): the body restarts straight, the gait clock at `stamp` [s], the
  /// first decision reads the pose of `stamp`. `episode_seed` goes to Policy::beginEpisode.
  void start(const PlanePoint& goal, double stamp, std::uint64_t episode_seed = 0);
  /// Ends the goal with `state` (STOPPED or ABORTED) and `reason`: the targets freeze where they are.
  void stop(ControllerState state, const std::string& reason);
  /// True when a decision is due by `now` [s] whose pose has not arrived, or (with scans) while no scan of
  /// its stamp or later has: the newest scan at or before the stamp may still be on its way. A lockstep
  /// caller may wait for them before tick(now), so the gait switches on time and on the scan of its stamp.
  bool waitingForPose(double now) const;
  /// The stamp [s] of the next decision (the goal's start + whole actions).
  double nextDecisionStamp() const;
  /// The joint targets for the command period that starts at `now` [s] (a hold unless ACTIVE).
  JointCommand tick(double now);

  const ControllerStatus& status() const { return status_; }
  /// The newest pose's stamp [s]; nothing before the first.
  std::optional<double> newestPoseStamp() const { return poses_.newestStamp(); }
  const PlanePoint& goal() const { return goal_; }
  double goalTolerance() const { return tolerance_; }
  int stepsPerAction() const { return steps_per_action_; }
  double commandPeriod() const { return dt_; }  ///< [s], the physics time step
  bool usesRanges() const;
  Gait currentGait() const { return gaits_.currentGait(); }

private:
  /// The decision due at step `due` taken at step `k` from `pose`; false when it ended the goal.
  bool decide(long long due, long long k, const HeadPose& pose);
  const std::vector<double>* scanFor(double stamp) const;

  TaskConfig task_;
  Policy& policy_;
  RobotControllerConfig config_;
  double tolerance_;
  double dt_;
  int steps_per_action_;
  GaitGenerator gaits_;
  ObservationBuilder observations_;
  JointCommandShaper shaper_;
  PoseBuffer poses_;
  std::deque<std::pair<double, std::vector<double>>> scans_;  ///< (stamp [s], ranges [m]), oldest first
  PlanePoint goal_;
  ControllerStatus status_;
  double start_stamp_ = 0.0;
  long long next_decision_ = 0;  ///< the step of the next decision due
  std::vector<double> command_, command_next_, velocity_;
  double sensor_offset_;                  ///< the rays start this far ahead of the head's centre [m]
  std::unique_ptr<Navigator> navigator_;  ///< with navigation.enabled
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_ROBOT_ROBOT_CONTROLLER_H
