#include "snake_ddqn/rl/task/task_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{
[[noreturn]] void failTask(const std::string& key, double value, const std::string& expected)
{
  std::ostringstream v;
  v << value;
  throw ConfigError("task: key '" + key + "': value '" + v.str() + "' is invalid: expected " + expected);
}
const FieldTable<CameraSensingConfig>& cameraSensingFields();
}  // namespace

void TaskConfig::validate() const
{
  if (!(arena_length > 0.0))
    failTask("arena_length", arena_length, "a positive length [m]");
  if (!(arena_width > 0.0))
    failTask("arena_width", arena_width, "a positive length [m]");
  if (!(start_margin >= 0.0) || 2.0 * start_margin >= std::min(arena_length, arena_width))
    failTask("start_margin", start_margin, "in [0, min(arena_length, arena_width) / 2) [m]");
  const double usable_x = arena_length - 2.0 * start_margin;
  const double usable_y = arena_width - 2.0 * start_margin;
  // Rejection sampling of the goal needs a reasonable chance of success: keep the distance below 90 % of
  // the usable diagonal.
  const double max_distance = 0.9 * std::hypot(usable_x, usable_y);
  if (!(min_goal_distance >= 0.0) || min_goal_distance > max_distance)
  {
    std::ostringstream range;
    range << "in [0, " << max_distance << "] (90 % of the diagonal inside start_margin) [m]";
    failTask("min_goal_distance", min_goal_distance, range.str());
  }
  if (!(goal_radius > 0.0))
    failTask("goal_radius", goal_radius, "a positive distance [m]");
  if (!(beta_penalty_scale > 0.0))
    failTask("beta_penalty_scale", beta_penalty_scale, "a positive angle [deg]");
  if (!std::isfinite(goal_reward))
    failTask("goal_reward", goal_reward, "a finite reward");
  if (!(collision_penalty >= 0.0) || !std::isfinite(collision_penalty))
    failTask("collision_penalty", collision_penalty, "a finite reward >= 0");
  validateRangeSensor(range_sensor, "task: range_sensor");
  checkFields("task: camera_sensing", cameraSensingFields(), camera_sensing);
  if (goal_sensing == GoalSensing::CAMERA && observation == TaskObservation::HISTORY)
    throw ConfigError("task: key 'goal_sensing': value 'camera' with observation 'history' is invalid: expected "
                      "observation paper or obstacles (history uses all six rows of the input; camera sensing on "
                      "it is not built)");
  if (obstacles.empty())
    throw ConfigError("task: key 'obstacles': value '' is invalid: expected a layout name or none");
}

void checkGoalSensing(const TaskConfig& task, bool camera_enabled, bool navigation_enabled)
{
  if (task.goal_sensing != GoalSensing::CAMERA)
    return;
  const std::string key = "task: key 'goal_sensing': value 'camera' ";
  if (!camera_enabled)
    throw ConfigError(key + "needs the camera: expected camera.enabled true (e.g. --overrides "
                            "config/camera_sensing.yaml), or goal_sensing simulator");
  if (navigation_enabled)
    throw ConfigError(key + "with navigation.enabled: expected the planner off (it plans towards the goal's "
                            "position, which camera sensing does not know), or goal_sensing simulator");
}

const char* goalDetectorKindName(GoalDetectorKind kind)
{
  return kind == GoalDetectorKind::LEARNED ? "learned" : "colour";
}

const char* goalSensingName(GoalSensing sensing)
{
  return sensing == GoalSensing::CAMERA ? "camera" : "simulator";
}

const char* taskObservationName(TaskObservation observation)
{
  switch (observation)
  {
    case TaskObservation::HISTORY:
      return "history";
    case TaskObservation::OBSTACLES:
      return "obstacles";
    case TaskObservation::PAPER:
      break;
  }
  return "paper";
}

namespace
{
const std::vector<std::string> kObservationNames = { "paper", "history", "obstacles" };
const std::vector<std::string> kGoalSensingNames = { "simulator", "camera" };
const std::vector<std::string> kGoalDetectorNames = { "colour", "learned" };

const FieldTable<CameraSensingConfig>& cameraSensingFields()
{
  using C = CameraSensingConfig;
  static const FieldTable<C> table = {
    field("latency", &C::latency, 0, 100, "actions", "the observation uses the detection of this many actions ago"),
    field("drop_probability", &C::drop_probability, 0.0, 1.0, "", "a frame's detection is lost with this probability"),
    field("detector",
          NamedMember<C>{ [](const C& c) { return std::string(goalDetectorKindName(c.detector)); },
                          [](C& c, const std::string& v) {
                            c.detector = v == "learned" ? GoalDetectorKind::LEARNED : GoalDetectorKind::COLOUR;
                          } },
          kGoalDetectorNames, "colour (the classical detector) or learned (models/goal_detector.pt's network)"),
    field("detector_weights", &C::detector_weights, "the learned detector's weights file; empty: the package's"),
  };
  return table;
}

const FieldTable<RangeSensorConfig>& rangeSensorFields()
{
  using R = RangeSensorConfig;
  static const FieldTable<R> table = {
    field("rays", &R::rays, 2, 100000, "", "a fan of this many rays"),
    field("field_of_view", &R::field_of_view, 1e-6, 360.0, "deg", "centred on the heading"),
    field("range_max", &R::range_max, 1e-3, 1000.0, "m", "a ray sees nothing beyond"),
  };
  return table;
}

const FieldTable<TaskConfig>& taskFields()
{
  using T = TaskConfig;
  static const FieldTable<T> table = {
    field("arena_length", &T::arena_length, 0.1, 1000.0, "m", "along x"),
    field("arena_width", &T::arena_width, 0.1, 1000.0, "m", "along y"),
    field("goal_radius", &T::goal_radius, 0.01, 100.0, "m", "head within this of the goal ends the episode"),
    field("min_goal_distance", &T::min_goal_distance, 0.0, 1000.0, "m", "start to goal at reset, at least"),
    field("start_margin", &T::start_margin, 0.0, 100.0, "m", "start and goal this far inside the edge"),
    field("goal_reward", &T::goal_reward, -1e6, 1e6, "", "Eq. 12, terminal"),
    field("beta_penalty_scale", &T::beta_penalty_scale, 1e-6, 1e6, "deg", "Eq. 12: -1 - |beta / scale|"),
    field("observation",
          NamedMember<T>{ [](const T& t) { return std::string(taskObservationName(t.observation)); },
                          [](T& t, const std::string& v) {
                            t.observation = v == "history"     ? TaskObservation::HISTORY
                                            : v == "obstacles" ? TaskObservation::OBSTACLES
                                                               : TaskObservation::PAPER;
                          } },
          kObservationNames,
          "paper (Eq. 10-11), history (also the last step's advance, action, turn) or obstacles (also the ranges)"),
    field("obstacles", &T::obstacles, "a layout of the obstacle layouts file, or none"),
    field("collision_penalty", &T::collision_penalty, 0.0, 1e6, "", "per step with an obstacle contact"),
    field("terminate_on_contact", &T::terminate_on_contact, "a contact ends the episode"),
    field("map_start_jitter", &T::map_start_jitter, 0.0, 10.0, "m", "a map's start and goal move by up to"),
    field("map_heading_jitter", &T::map_heading_jitter, 0.0, 180.0, "deg", "a map's start heading turns by up to"),
    field("arena_walls", &T::arena_walls, "with obstacles, wall the arena's edge"),
    field("goal_sensing",
          NamedMember<T>{ [](const T& t) { return std::string(goalSensingName(t.goal_sensing)); },
                          [](T& t, const std::string& v) {
                            t.goal_sensing = v == "camera" ? GoalSensing::CAMERA : GoalSensing::SIMULATOR;
                          } },
          kGoalSensingNames, "simulator (the paper's beta) or camera (the head camera's goal detection)"),
  };
  return table;
}
}  // namespace

TaskConfig taskConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader r(root, source);
  TaskConfig c;
  readFields(r, taskFields(), c);
  readChildFields(r, "range_sensor", rangeSensorFields(), c.range_sensor);
  readChildFields(r, "camera_sensing", cameraSensingFields(), c.camera_sensing);
  r.finish();
  validateFrom(source, c);
  return c;
}

YAML::Node taskConfigToYaml(const TaskConfig& config)
{
  YAML::Node node = fieldsToYaml(taskFields(), config);
  node["range_sensor"] = fieldsToYaml(rangeSensorFields(), config.range_sensor);
  node["camera_sensing"] = fieldsToYaml(cameraSensingFields(), config.camera_sensing);
  return node;
}

TaskConfig loadTaskConfig(const std::string& path)
{
  return taskConfigFromYaml(loadYamlFile(path), path);
}

}  // namespace snake_ddqn
