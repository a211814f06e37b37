#include "snake_ddqn/ros/node_params.h"

#include <climits>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "snake_ddqn/common/config_fields.h"
#include "snake_ddqn/ros/snake_urdf.h"

namespace snake_ddqn
{
namespace
{
/// Parameters of the other node: a clear hint instead of a bare "unknown key".
const std::map<std::string, std::string> kTrainOnlyHints = {
  { "resume", "is a train_node parameter" },
};
const std::map<std::string, std::string> kEvaluateOnlyHints = {
  { "episodes", "is an evaluate_node parameter: train_node reads ~training/episodes" },
  { "seed", "is an evaluate_node parameter: train_node reads ~training/seed" },
  { "policy", "is an evaluate_node parameter" },
  { "checkpoint", "is an evaluate_node parameter (to continue training set ~resume: true)" },
  { "heuristic_threshold_deg", "is an evaluate_node parameter" },
};
/// Parameters renamed to say their unit.
const std::map<std::string, std::string> kRenamedHints = {
  { "heuristic_threshold", "was renamed heuristic_threshold_deg (the dead band is in degrees)" },
};

std::string absolutePath(const std::string& path)
{
  return std::filesystem::absolute(path).lexically_normal().string();
}

[[noreturn]] void failKey(const std::string& context, const std::string& key, const std::string& what)
{
  throw ConfigError(context + ": key '" + key + "': " + what);
}

void rejectKeysOfTheOtherNode(const YAML::Node& ns, const std::string& context,
                              const std::map<std::string, std::string>& hints)
{
  for (const auto& [key, hint] : hints)
    if (yamlMember(ns, key).IsDefined())
      failKey(context, key, "unknown parameter here: '" + key + "' " + hint);
}

/// A private namespace that is a mapping (or empty), without the other nodes' keys.
void checkNamespace(const YAML::Node& ns, const std::string& context)
{
  if (ns.IsDefined() && !ns.IsNull() && !ns.IsMap())
    throw ConfigError(context + ": the private namespace holds a single value: expected parameters under it");
  rejectKeysOfTheOtherNode(ns, context, kTrainOnlyHints);
  rejectKeysOfTheOtherNode(ns, context, kRenamedHints);
}

const FieldTable<CommonNodeParams>& commonFields()
{
  using C = CommonNodeParams;
  static const FieldTable<C> table = {
    field("publish_rate", &C::publish_rate, 0.0, 1000.0, "Hz", "pose, markers and TF at most this often"),
    field("real_time_factor", &C::real_time_factor, 0.0, 1000.0, "", "simulated / wall time; 0 = unpaced"),
    field("wait_for_subscribers", &C::wait_for_subscribers, 0.0, 3600.0, "s", "for the main topic's first one"),
    field("world_frame", &C::world_frame, "fixed frame of poses, markers and TF"),
    field("base_frame", &C::base_frame, "frame of the head link; its prefix names the other links"),
    field("publish_clock", &C::publish_clock, "publish /clock with the simulated time"),
  };
  return table;
}

const FieldTable<EvaluateNodeParams>& evaluateFields()
{
  using E = EvaluateNodeParams;
  static const FieldTable<E> table = [] {
    FieldTable<E> t = {
      field("episodes", &E::episodes, 1, 1000000, "episodes", "to run"),
      field("seed", &E::seed, 0, LLONG_MAX, "", "episode i resets with episodeSeed(seed, i)"),
      field("policy", &E::policy, "checkpoint | heuristic | avoider | random"),
      field("checkpoint", &E::checkpoint, "with policy checkpoint"),
      field("heuristic_threshold_deg", &E::heuristic_threshold, 0.0, 180.0, "deg", "dead band of the heuristic"),
    };
    t[2].choices = { "checkpoint", "heuristic", "avoider", "random" };
    return t;
  }();
  return table;
}

/// Copies every key of `from` (a mapping) into `to`.
void addAll(YAML::Node& to, const YAML::Node& from)
{
  for (auto it = from.begin(); it != from.end(); ++it)
    to[it->first.Scalar()] = it->second;
}

/// Reads what both nodes share. `reader` is over the whole namespace; node-specific keys are read by the
/// caller before finish().
void readCommon(ConfigReader& reader, const YAML::Node& ns, const std::string& ns_name, const NodeDefaults& defaults,
                CommonNodeParams& p)
{
  const std::string& context = reader.context();
  RunSources sources;
  sources.config_dir = reader.getString("config_dir", defaults.config_dir);
  sources.terrains_file = reader.getString("terrains_file", sources.terrains_file);
  sources.obstacles_file = reader.getString("obstacles_file", sources.obstacles_file);
  sources.model = reader.getString("model", sources.model);
  sources.terrain = reader.getString("terrain", sources.terrain);
  sources.overrides = YAML::Node(YAML::NodeType::Map);
  for (const std::string& section : kRunSections)
  {
    reader.child(section);  // a mapping or absent; marks the key as known
    const YAML::Node over = yamlMember(ns, section);
    if (over.IsDefined())
      sources.overrides.force_insert(section, over);
  }
  sources.overrides_source = "rosparam " + ns_name;
  sources.terrains_file_context = context + ": key 'terrains_file'";
  sources.obstacles_file_context = context + ": key 'obstacles_file'";
  sources.model_context = context + ": key 'model'";
  sources.terrain_context = context + ": key 'terrain'";
  readFields(reader, commonFields(), p);
  // tf2 refuses a frame id that is empty or starts with '/'.
  const auto check_frame = [&context](const std::string& key, const std::string& frame) {
    if (frame.empty() || frame.front() == '/')
      failKey(context, key, "value '" + frame + "' is invalid: expected a tf2 frame id (not empty, no leading '/')");
  };
  check_frame("world_frame", p.world_frame);
  check_frame("base_frame", p.base_frame);
  if (p.base_frame == p.world_frame)
    failKey(context, "base_frame", "value '" + p.base_frame + "' is invalid: expected a frame other than ~world_frame");
  static_cast<RunConfig&>(p) = loadRunConfig(sources);
  addAll(p.node_values, fieldsToYaml(commonFields(), p));
}
}  // namespace

std::string CommonNodeParams::describe() const
{
  YAML::Node all = YAML::Clone(node_values);
  addAll(all, effective());
  YAML::Emitter out;
  out << all;
  return out.c_str();
}

TrainNodeParams trainNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name, const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  if (ns.IsDefined() && !ns.IsNull() && !ns.IsMap())
    throw ConfigError(context + ": the private namespace holds a single value: expected parameters under it");
  rejectKeysOfTheOtherNode(ns, context, kEvaluateOnlyHints);
  ConfigReader reader(ns, context);
  TrainNodeParams p;
  readCommon(reader, ns, ns_name, defaults, p);
  const bool has_output_dir = reader.has("output_dir");
  const std::string output_dir = reader.getString("output_dir", p.training.output_dir);
  p.resume = reader.getBool("resume", p.resume);
  reader.finish();

  if (output_dir.empty())
    failKey(context, "output_dir", "value '' is invalid: expected a directory path");
  p.output_dir = absolutePath(output_dir);
  p.training.output_dir = p.output_dir;  // the trainer writes where the node says
  // A step redone by the overlapped loop replays its episode, which pacing would show on screen at its pace.
  if (p.real_time_factor > 0.0 && p.training.overlap_physics)
  {
    std::ostringstream value;
    value << p.real_time_factor;
    failKey(context, "real_time_factor",
            "value '" + value.str() +
                "' is invalid: expected 0 while training/overlap_physics is true (a paced run replays an episode "
                "whenever the overlapped loop redoes a step); set one of them");
  }
  if (p.resume)
  {
    p.resume_checkpoint = p.output_dir + "/latest.pt";
    if (!std::filesystem::is_regular_file(p.resume_checkpoint))
      failKey(context, "resume", "true, but there is no checkpoint to resume from: '" + p.resume_checkpoint +
                                     "' does not exist (train once without ~resume, or set ~output_dir)");
  }
  p.node_values["output_dir"] = p.output_dir;
  p.node_values["output_dir_from"] = has_output_dir ? "~output_dir" : "~training/output_dir";
  p.node_values["resume"] = p.resume;
  if (p.resume)
    p.node_values["resume_checkpoint"] = p.resume_checkpoint;
  return p;
}

EvaluateNodeParams evaluateNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  checkNamespace(ns, context);
  ConfigReader reader(ns, context);
  EvaluateNodeParams p;
  readCommon(reader, ns, ns_name, defaults, p);
  p.output_dir = reader.getString("output_dir", p.output_dir);
  p.checkpoint = defaults.default_checkpoint;
  readFields(reader, evaluateFields(), p);
  reader.finish();

  if (p.output_dir.empty())
    failKey(context, "output_dir", "value '' is invalid: expected a directory path");
  p.output_dir = absolutePath(p.output_dir);
  if (p.policy == "checkpoint")
  {
    p.checkpoint = absolutePath(p.checkpoint);
    if (!std::filesystem::is_regular_file(p.checkpoint))
      failKey(context, "checkpoint", "file '" + p.checkpoint + "' does not exist (train first, or set ~checkpoint, "
                                     "or use ~policy heuristic or random)");
  }
  p.node_values["output_dir"] = p.output_dir;
  addAll(p.node_values, fieldsToYaml(evaluateFields(), p));
  if (p.policy != "checkpoint")
    p.node_values["checkpoint"] = "(unused with this policy)";
  return p;
}

namespace
{
const FieldTable<ControllerNodeParams>& controllerFields()
{
  using C = ControllerNodeParams;
  static const FieldTable<C> table = [] {
    FieldTable<C> t = {
      field("policy", &C::policy, "checkpoint | heuristic | avoider"),
      field("checkpoint", &C::checkpoint, "the policy file, with policy checkpoint"),
      field("heuristic_threshold_deg", &C::heuristic_threshold, 0.0, 180.0, "deg", "dead band of the heuristic"),
      field("pose_source", &C::pose_source, "pose | odometry | tf"),
      field("command_type", &C::command_type, "trajectory | array"),
      field("tick", &C::tick, "joint_states | timer"),
      field("pose_wait", &C::pose_wait, 0.0, 10.0, "s", "at a decision, wait this long for its pose (wall)"),
    };
    t[0].choices = { "checkpoint", "heuristic", "avoider" };
    t[3].choices = { "pose", "odometry", "tf" };
    t[4].choices = { "trajectory", "array" };
    t[5].choices = { "joint_states", "timer" };
    return t;
  }();
  return table;
}

const FieldTable<RobotSimNodeParams>& robotSimFields()
{
  using R = RobotSimNodeParams;
  static const FieldTable<R> table = [] {
    FieldTable<R> t = {
      field("mode", &R::mode, "lockstep | real_time"),
    };
    t[0].choices = { "lockstep", "real_time" };
    return t;
  }();
  return table;
}

/// ~joint_names, ~joint_signs, ~joint_offsets: the robot's joints in the model's order (joint 0 at the head).
std::vector<JointMapping> readJointMap(ConfigReader& reader, const RunConfig& run, const std::string& context)
{
  const int count = run.snake.jointCount();
  std::vector<std::string> urdf_names;
  for (int k = 0; k < count; ++k)
    urdf_names.push_back(jointName(k));
  const std::vector<std::string> names = reader.getStringList("joint_names", urdf_names);
  if (static_cast<int>(names.size()) != count)
    failKey(context, "joint_names", std::to_string(names.size()) + " names: expected one per joint of the snake, " +
                                        std::to_string(count) + ", head first");
  const std::vector<double> signs = reader.getDoubleList("joint_signs", std::vector<double>(count, 1.0), -1.0, 1.0, count);
  const std::vector<double> offsets =
      reader.getDoubleList("joint_offsets", std::vector<double>(count, 0.0), -10.0, 10.0, count);
  std::vector<JointMapping> joints;
  for (int k = 0; k < count; ++k)
  {
    if (signs[k] != 1.0 && signs[k] != -1.0)
      failKey(context, "joint_signs", "entry " + std::to_string(k) + " is " + std::to_string(signs[k]) +
                                          ": expected 1 or -1");
    joints.push_back(JointMapping{ names[k], signs[k], offsets[k] });
  }
  try
  {
    JointCommandShaper check(joints, JointLimits{});
  }
  catch (const std::invalid_argument& e)
  {
    failKey(context, "joint_names", e.what());
  }
  return joints;
}

}  // namespace

ControllerNodeParams controllerNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                                  const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  checkNamespace(ns, context);
  ConfigReader reader(ns, context);
  ControllerNodeParams p;
  readCommon(reader, ns, ns_name, defaults, p);
  p.checkpoint = defaults.default_checkpoint;
  readFields(reader, controllerFields(), p);
  RobotControllerConfig& c = p.controller;
  c.goal_tolerance = reader.getDouble("goal_tolerance", c.goal_tolerance, 0.0, 1000.0);
  c.max_actions = reader.getInt("max_actions", c.max_actions, 1, 1000000);
  c.pose_timeout = reader.getDouble("pose_timeout", c.pose_timeout, 1e-3, 3600.0);
  c.pose_max_gap = reader.getDouble("pose_max_gap", c.pose_max_gap, 1e-3, 10.0);
  c.scan_max_age = reader.getDouble("scan_max_age", c.scan_max_age, 1e-3, 10.0);
  c.limits.position = reader.getDouble("joint_position_limit", c.limits.position, 0.0, 10.0);
  c.limits.speed = reader.getDouble("joint_speed_limit", c.limits.speed, 1e-3, 1000.0);
  c.scan_for_policy = p.policy == "avoider";
  p.joints = readJointMap(reader, p, context);
  reader.finish();
  try
  {
    validateRobotControllerConfig(c, p.task);
  }
  catch (const ConfigError& e)
  {
    // "<key>: <what>" from the controller's check, with this namespace's context.
    const std::string message = e.what();
    const std::size_t colon = message.find(": ");
    failKey(context, message.substr(0, colon), message.substr(colon + 2));
  }
  if (p.policy == "checkpoint")
  {
    p.checkpoint = absolutePath(p.checkpoint);
    if (!std::filesystem::is_regular_file(p.checkpoint))
      failKey(context, "checkpoint", "file '" + p.checkpoint + "' does not exist (export a policy file, or use "
                                     "~policy heuristic or avoider)");
  }
  addAll(p.node_values, fieldsToYaml(controllerFields(), p));
  p.node_values["goal_tolerance"] = c.goal_tolerance == 0.0 ? p.task.goal_radius : c.goal_tolerance;
  p.node_values["max_actions"] = c.max_actions;
  p.node_values["pose_timeout"] = c.pose_timeout;
  p.node_values["pose_max_gap"] = c.pose_max_gap;
  p.node_values["scan_max_age"] = c.scan_max_age;
  p.node_values["joint_position_limit"] = c.limits.position == 0.0 ? p.snake.body.joint_limit : c.limits.position;
  p.node_values["joint_speed_limit"] = c.limits.speed;
  for (const JointMapping& j : p.joints)
    p.node_values["joints"].push_back(j.name + " = " + std::to_string(j.sign) + " * model + " + std::to_string(j.offset));
  return p;
}

RobotSimNodeParams robotSimNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  checkNamespace(ns, context);
  ConfigReader reader(ns, context);
  RobotSimNodeParams p;
  readCommon(reader, ns, ns_name, defaults, p);
  readFields(reader, robotSimFields(), p);
  p.joints = readJointMap(reader, p, context);
  ConfigReader faults = reader.child("faults");
  p.faults = labFaultsConfigFrom(faults, p.snake.jointCount(), p.snake.physics.time_step);
  reader.finish();
  addAll(p.node_values, fieldsToYaml(robotSimFields(), p));
  p.node_values["faults"] = labFaultsConfigToYaml(p.faults);
  return p;
}

}  // namespace snake_ddqn
