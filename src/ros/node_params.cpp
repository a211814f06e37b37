#include "snake_ddqn/ros/node_params.h"

#include <climits>
#include <filesystem>
#include <map>
#include <vector>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/ros/xmlrpc_yaml.h"

namespace snake_ddqn
{
namespace
{
/// The node's sections that are config files of their own; agent and training form ddqn.yaml.
const char* const kSectionFiles[][2] = { { "snake", "snake.yaml" },
                                          { "gaits", "gaits.yaml" },
                                          { "task", "task.yaml" } };
const char* const kDdqnSections[] = { "agent", "training" };

/// Parameters of the other node: a clear hint instead of a bare "unknown key".
const std::map<std::string, std::string> kTrainOnlyHints = {
  { "resume", "is a train_node parameter" },
};
const std::map<std::string, std::string> kEvaluateOnlyHints = {
  { "episodes", "is an evaluate_node parameter: train_node reads ~training/episodes" },
  { "seed", "is an evaluate_node parameter: train_node reads ~training/seed" },
  { "policy", "is an evaluate_node parameter" },
  { "checkpoint", "is an evaluate_node parameter (to continue training set ~resume: true)" },
  { "heuristic_threshold", "is an evaluate_node parameter" },
};

/// The value of `key` in mapping `map`, or an undefined node (without inserting anything).
YAML::Node member(const YAML::Node& map, const std::string& key)
{
  if (map && map.IsMap())
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first.Scalar() == key)
        return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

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
    if (member(ns, key).IsDefined())
      failKey(context, key, "unknown parameter here: '" + key + "' " + hint);
}

/// A double as its shortest exact text (0.6, not 0.59999999999999998) for the log of values in effect.
YAML::Node number(double value)
{
  return YAML::Node(doubleToYamlText(value));
}

YAML::Node terrainToYaml(const TerrainConfig& t)
{
  YAML::Node node(YAML::NodeType::Map);
  node["name"] = t.name;
  node["friction"] = number(t.friction);
  node["anisotropy_along"] = number(t.anisotropy_along);
  node["anisotropy_side"] = number(t.anisotropy_side);
  node["rolling_friction"] = number(t.rolling_friction);
  node["spinning_friction"] = number(t.spinning_friction);
  node["restitution"] = number(t.restitution);
  node["linear_damping"] = number(t.linear_damping);
  node["angular_damping"] = number(t.angular_damping);
  node["contact_stiffness"] = number(t.contact_stiffness);
  node["contact_damping"] = number(t.contact_damping);
  return node;
}

/// Reads what both nodes share. `reader` is over the whole namespace; node-specific keys are read by the
/// caller before finish().
void readCommon(ConfigReader& reader, const YAML::Node& ns, const std::string& ns_name, const NodeDefaults& defaults,
                CommonNodeParams& p)
{
  const std::string& context = reader.context();
  p.config_dir = absolutePath(reader.getString("config_dir", defaults.config_dir));
  p.terrains_file = absolutePath(reader.getString("terrains_file", p.config_dir + "/terrains.yaml"));
  p.terrain_name = reader.getString("terrain", "mud");
  p.publish_rate = reader.getDouble("publish_rate", 10.0, 0.0, 1000.0);
  p.real_time_factor = reader.getDouble("real_time_factor", 0.0, 0.0, 1000.0);
  p.wait_for_subscribers = reader.getDouble("wait_for_subscribers", 0.0, 0.0, 3600.0);

  YAML::Node sections(YAML::NodeType::Map);
  for (const auto& [section, file] : kSectionFiles)
  {
    reader.child(section);  // a mapping or absent; marks the key as known
    const std::string path = p.config_dir + "/" + file;
    const YAML::Node over = member(ns, section);
    const std::string source =
        over.IsDefined() ? path + " with rosparam " + ns_name + "/" + section + " over it" : path;
    const YAML::Node merged = mergeYaml(loadYamlFile(path), over);
    if (std::string(section) == "snake")
      p.snake = snakeConfigFromYaml(merged, source);
    else if (std::string(section) == "gaits")
      p.gaits = gaitConfigFromYaml(merged, source);
    else
      p.task = taskConfigFromYaml(merged, source);
    sections[section] = merged;
  }

  const std::string ddqn_path = p.config_dir + "/ddqn.yaml";
  YAML::Node ddqn_over(YAML::NodeType::Map);
  std::string ddqn_source = ddqn_path;
  for (const char* section : kDdqnSections)
  {
    reader.child(section);
    const YAML::Node over = member(ns, section);
    if (!over.IsDefined())
      continue;
    ddqn_over[section] = over;
    ddqn_source += std::string(ddqn_source == ddqn_path ? " with rosparam " : " and ") + ns_name + "/" + section;
  }
  if (ddqn_source != ddqn_path)
    ddqn_source += " over it";
  ddqnConfigFromYaml(mergeYaml(loadYamlFile(ddqn_path), ddqn_over), ddqn_source, p.agent, p.training);

  TerrainLibrary library;
  try
  {
    library = TerrainLibrary::load(p.terrains_file);
  }
  catch (const ConfigError& e)
  {
    failKey(context, "terrains_file", e.what());
  }
  try
  {
    p.terrain = library.get(p.terrain_name);
  }
  catch (const ConfigError& e)
  {
    failKey(context, "terrain", e.what());
  }

  p.effective = YAML::Node(YAML::NodeType::Map);
  p.effective["config_dir"] = p.config_dir;
  p.effective["terrains_file"] = p.terrains_file;
  p.effective["terrain"] = p.terrain_name;
  p.effective["publish_rate"] = number(p.publish_rate);
  p.effective["real_time_factor"] = number(p.real_time_factor);
  p.effective["wait_for_subscribers"] = number(p.wait_for_subscribers);
  for (auto it = sections.begin(); it != sections.end(); ++it)
    p.effective[it->first.Scalar()] = it->second;
  const YAML::Node ddqn = YAML::Load(ddqnConfigToYaml(p.agent, p.training));
  for (auto it = ddqn.begin(); it != ddqn.end(); ++it)
    p.effective[it->first.Scalar()] = it->second;
  p.effective["terrain_definition"] = terrainToYaml(p.terrain);
}
}  // namespace

std::string CommonNodeParams::describe() const
{
  YAML::Emitter out;
  out << effective;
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
  p.resume = reader.getBool("resume", false);
  reader.finish();

  if (output_dir.empty())
    failKey(context, "output_dir", "value '' is invalid: expected a directory path");
  p.output_dir = absolutePath(output_dir);
  p.training.output_dir = p.output_dir;  // the trainer writes where the node says
  if (p.resume)
  {
    p.resume_checkpoint = p.output_dir + "/latest.pt";
    if (!std::filesystem::is_regular_file(p.resume_checkpoint))
      failKey(context, "resume", "true, but there is no checkpoint to resume from: '" + p.resume_checkpoint +
                                     "' does not exist (train once without ~resume, or set ~output_dir)");
  }
  p.effective["output_dir"] = p.output_dir;
  p.effective["output_dir_from"] = has_output_dir ? "~output_dir" : "~training/output_dir";
  p.effective["resume"] = p.resume;
  if (p.resume)
    p.effective["resume_checkpoint"] = p.resume_checkpoint;
  // The trainer reads its output directory from the training section: show that it is the same.
  p.effective["training"]["output_dir"] = p.output_dir;
  return p;
}

EvaluateNodeParams evaluateNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  if (ns.IsDefined() && !ns.IsNull() && !ns.IsMap())
    throw ConfigError(context + ": the private namespace holds a single value: expected parameters under it");
  rejectKeysOfTheOtherNode(ns, context, kTrainOnlyHints);
  ConfigReader reader(ns, context);
  EvaluateNodeParams p;
  readCommon(reader, ns, ns_name, defaults, p);
  p.output_dir = reader.getString("output_dir", "results/eval");
  p.episodes = reader.getInt("episodes", 50, 1, 1000000);
  p.seed = static_cast<std::uint64_t>(reader.getInt64("seed", 2021, 0, LLONG_MAX));
  p.policy = reader.getString("policy", "checkpoint", { "checkpoint", "heuristic", "random" });
  p.checkpoint = reader.getString("checkpoint", defaults.default_checkpoint);
  p.heuristic_threshold = reader.getDouble("heuristic_threshold", 15.0, 0.0, 180.0);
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
  p.effective["output_dir"] = p.output_dir;
  p.effective["episodes"] = p.episodes;
  p.effective["seed"] = p.seed;
  p.effective["policy"] = p.policy;
  p.effective["checkpoint"] = p.policy == "checkpoint" ? p.checkpoint : std::string("(unused with this policy)");
  p.effective["heuristic_threshold"] = number(p.heuristic_threshold);
  return p;
}

}  // namespace snake_ddqn
