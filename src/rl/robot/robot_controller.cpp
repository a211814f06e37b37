// The trained policy driving a robot from stamped poses and scans.
#include "snake_ddqn/rl/robot/robot_controller.h"

#include <cmath>
#include <sstream>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
std::string seconds(double s)
{
  std::ostringstream text;
  text.precision(3);
  text << s << " s";
  return text.str();
}
}  // namespace

const char* controllerStateName(ControllerState state)
{
  switch (state)
  {
    case ControllerState::IDLE: return "idle";
    case ControllerState::ACTIVE: return "active";
    case ControllerState::SUCCEEDED: return "succeeded";
    case ControllerState::ABORTED: return "aborted";
    case ControllerState::STOPPED: return "stopped";
  }
  return "?";
}

void validateRobotControllerConfig(const RobotControllerConfig& config, const TaskConfig& task)
{
  auto positive = [](double value, const char* key, const char* unit) {
    if (!(value > 0.0) || !std::isfinite(value))
    {
      std::ostringstream text;
      text << key << ": " << value << " " << unit << ", expected > 0";
      throw ConfigError(text.str());
    }
  };
  if (config.goal_tolerance != 0.0 && !(config.goal_tolerance >= task.goal_radius && std::isfinite(config.goal_tolerance)))
  {
    std::ostringstream text;
    text << "goal_tolerance: " << config.goal_tolerance << " m, expected at least the goal_radius the policy was "
         << "trained with, " << task.goal_radius << " m (it never learned to come closer), or 0 for that radius";
    throw ConfigError(text.str());
  }
  if (task.goal_sensing != GoalSensing::SIMULATOR)
    throw ConfigError(std::string("task: key 'goal_sensing': value '") + goalSensingName(task.goal_sensing) +
                      "' is invalid for the robot controller: expected simulator (it steers by the pose "
                      "estimate and the goal; a policy of camera sensing needs its detections, not built here)");
  if (config.max_actions < 1)
    throw ConfigError("max_actions: " + std::to_string(config.max_actions) + ", expected >= 1");
  positive(config.pose_timeout, "pose_timeout", "s");
  positive(config.pose_max_gap, "pose_max_gap", "s");
  positive(config.scan_max_age, "scan_max_age", "s");
  if (config.limits.position != 0.0)
    positive(config.limits.position, "joint_position_limit", "rad");
  positive(config.limits.speed, "joint_speed_limit", "rad/s");
}

RobotController::RobotController(const SnakeConfig& snake, const GaitConfig& gaits, const TaskConfig& task,
                                 Policy& policy, RobotControllerConfig config, std::vector<JointMapping> joints)
  : task_(task)
  , policy_(policy)
  , config_((validateRobotControllerConfig(config, task), config))
  , tolerance_(config.goal_tolerance == 0.0 ? task.goal_radius : config.goal_tolerance)
  , dt_(snake.physics.time_step)
  , steps_per_action_(static_cast<int>(std::lround(gaits.action_duration / snake.physics.time_step)))
  , gaits_(gaits, snake.jointCount(), snake.body.first_joint_is_pitch)
  , observations_(task.observation, task.range_sensor)
  , shaper_((joints.size() == static_cast<std::size_t>(snake.jointCount())
                 ? std::move(joints)
                 : throw ConfigError("joint map: " + std::to_string(joints.size()) + " joints, the snake has " +
                                     std::to_string(snake.jointCount()))),
            JointLimits{ config.limits.position == 0.0 ? snake.body.joint_limit : config.limits.position,
                         config.limits.speed })
  , poses_(std::max(2.0, 2.0 * gaits.action_duration + config.pose_timeout))
  , sensor_offset_(snake.body.rangeSensorOffset())
{
  if (steps_per_action_ < 1)
    throw ConfigError("action_duration: " + std::to_string(gaits.action_duration) +
                      " s, shorter than one physics step");
}

void RobotController::setNavigation(const NavigationConfig& navigation)
{
  if (!navigation.enabled)
  {
    navigator_.reset();
    return;
  }
  navigator_ = std::make_unique<Navigator>(navigation, task_.range_sensor, sensor_offset_);
}

bool RobotController::usesRanges() const
{
  return observations_.needsRanges() || config_.scan_for_policy || navigator_ != nullptr;
}

bool RobotController::addPose(const StampedPose& pose)
{
  return poses_.add(pose);
}

void RobotController::addScan(double stamp, const std::vector<double>& ranges)
{
  if (!std::isfinite(stamp) || static_cast<int>(ranges.size()) != task_.range_sensor.rays)
    return;
  scans_.emplace_back(stamp, ranges);
  // Kept for as long as poses are: a decision never reads an older scan than its pose allows.
  while (scans_.size() > 1 && scans_.front().first < stamp - (2.0 * steps_per_action_ * dt_ + config_.scan_max_age))
    scans_.pop_front();
}

void RobotController::start(const PlanePoint& goal, double stamp, std::uint64_t episode_seed)
{
  goal_ = goal;
  start_stamp_ = stamp;
  next_decision_ = 0;
  status_ = ControllerStatus{};
  status_.state = ControllerState::ACTIVE;
  gaits_.reset();
  shaper_.reset();
  policy_.beginEpisode(episode_seed);
}

void RobotController::stop(ControllerState state, const std::string& reason)
{
  if (status_.state != ControllerState::ACTIVE)
    return;
  status_.state = state;
  status_.reason = reason;
}

const std::vector<double>* RobotController::scanFor(double stamp) const
{
  for (auto it = scans_.rbegin(); it != scans_.rend(); ++it)
    if (it->first <= stamp + PoseBuffer::kSameStamp)
      return stamp - it->first <= config_.scan_max_age ? &it->second : nullptr;
  return nullptr;
}

bool RobotController::waitingForPose(double now) const
{
  if (status_.state != ControllerState::ACTIVE)
    return false;
  const long long k = std::llround((now - start_stamp_) / dt_);
  if (k < next_decision_)
    return false;
  const double stamp = nextDecisionStamp();
  const bool scan_behind = usesRanges() && (scans_.empty() || scans_.back().first < stamp - PoseBuffer::kSameStamp);
  return !poses_.at(stamp, config_.pose_max_gap) || scan_behind;
}

double RobotController::nextDecisionStamp() const
{
  return start_stamp_ + static_cast<double>(next_decision_) * dt_;
}

bool RobotController::decide(long long due, long long k, const HeadPose& pose)
{
  const double stamp = start_stamp_ + static_cast<double>(due) * dt_;
  const GoalSighting sighting = sightGoal(pose, goal_);
  const std::vector<double>* scan = usesRanges() ? scanFor(stamp) : nullptr;
  const std::vector<double>* observed = observations_.needsRanges() ? scan : nullptr;
  if (navigator_ && scan)  // tick() decides only with the scan of the stamp when usesRanges()
  {
    if (due == 0)
      navigator_->reset(pose, *scan, goal_);
    else
      navigator_->update(pose, *scan);
    status_.local_goal = navigator_->localGoal();
    status_.navigation = navigator_->counts();
  }
  const GoalSighting steering = steeringSighting(pose, goal_, navigator_.get());
  if (due == 0)
    observations_.reset(steering, observed);
  else
    observations_.update(status_.last_action, steering, observed);
  status_.beta_deg = sighting.beta_deg;
  status_.distance = sighting.distance;
  status_.last_decision_stamp = stamp;
  if (k > due)
    ++status_.late_decisions;
  if (sighting.distance <= tolerance_)
  {
    stop(ControllerState::SUCCEEDED, "reached: the head is " + std::to_string(sighting.distance) +
                                         " m from the goal (goal_tolerance " + std::to_string(tolerance_) + " m)");
    return false;
  }
  if (status_.actions >= config_.max_actions)
  {
    stop(ControllerState::ABORTED, "not reached within max_actions " + std::to_string(config_.max_actions) +
                                       " (head " + std::to_string(sighting.distance) + " m from the goal)");
    return false;
  }
  EnvironmentInfo info;
  info.sim_time = static_cast<double>(due) * dt_;
  info.beta_deg = steering.beta_deg;
  info.goal_distance = sighting.distance;
  if (scan)
    info.ranges = RangeReading{ task_.range_sensor, *scan };
  info.local_goal = status_.local_goal;
  info.navigation = status_.navigation;
  const int action = policy_.selectAction(observations_.observe(), info);
  if (action < 0 || action >= kGaitCount)
  {
    stop(ControllerState::ABORTED, "the policy chose action " + std::to_string(action) + ", not a gait");
    return false;
  }
  gaits_.select(static_cast<Gait>(action), static_cast<double>(k) * dt_);
  status_.last_action = action;
  ++status_.actions;
  return true;
}

JointCommand RobotController::tick(double now)
{
  if (status_.state != ControllerState::ACTIVE)
    return shaper_.hold();
  const long long k = std::llround((now - start_stamp_) / dt_);
  if (k < 0)
    return shaper_.hold();  // a tick from before the goal's start: nothing to do yet
  // The watchdog: a pose source that stopped (or fell behind) freezes the targets.
  const auto newest = poses_.newestStamp();
  const double age = now - (newest ? *newest : start_stamp_);
  if (age > config_.pose_timeout)
  {
    stop(ControllerState::ABORTED, "no pose for " + seconds(age) + " (pose_timeout " + seconds(config_.pose_timeout) + ")");
    return shaper_.hold();
  }
  while (k >= next_decision_)
  {
    const double stamp = nextDecisionStamp();
    const auto pose = poses_.at(stamp, config_.pose_max_gap);
    if (!pose || (usesRanges() && !scanFor(stamp)))
    {
      if (k < next_decision_ + steps_per_action_)
        break;  // not arrived yet: the gait goes on, the decision waits
      ++status_.missed_decisions;
      next_decision_ += steps_per_action_;
      continue;
    }
    if (!decide(next_decision_, k, *pose))
      return shaper_.hold();
    next_decision_ += steps_per_action_;
  }
  // Servo target: the command at this step, with its rate over the coming step as feed-forward.
  const double t = static_cast<double>(k) * dt_;
  gaits_.command(t, command_);
  gaits_.command(t + dt_, command_next_);
  velocity_.resize(command_.size());
  for (std::size_t j = 0; j < command_.size(); ++j)
    velocity_[j] = (command_next_[j] - command_[j]) / dt_;
  JointCommand command = shaper_.shape(command_, velocity_, dt_);
  status_.limited_commands += command.limited ? 1 : 0;
  return command;
}

}  // namespace snake_ddqn
