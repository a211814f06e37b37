#include "snake_ddqn/ros/goal_detector_params.h"

#include <stdexcept>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"

namespace snake_ddqn
{
const std::vector<std::string>& goalDetectorNames()
{
  static const std::vector<std::string> names = { "colour", "learned" };
  return names;
}

GoalDetectorNodeParams goalDetectorNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                                      const NodeDefaults& defaults)
{
  const std::string context = "rosparam " + ns_name;
  if (ns.IsDefined() && !ns.IsNull() && !ns.IsMap())
    throw ConfigError(context + ": the private namespace holds a single value: expected parameters under it");
  ConfigReader reader(ns, context);
  GoalDetectorNodeParams p;
  p.detector = reader.getString("detector", p.detector, goalDetectorNames());
  const std::string config_dir = reader.getString("config_dir", defaults.config_dir);
  p.camera_file = reader.getString("camera_file", config_dir + "/camera.yaml");
  p.weights = reader.getString("weights", defaults.models_dir + "/goal_detector.pt");
  p.camera_overrides = reader.getStringList("camera_overrides", p.camera_overrides);
  p.queue_size = reader.getInt("queue_size", p.queue_size, 1, 100);
  reader.child("mount");  // read below, over the camera files'; marks the keys as known
  reader.child("plant");
  reader.finish();

  // camera_file, the camera sections of camera_overrides (the run's files: where the simulator's camera is
  // mounted), then ~mount and ~plant: read in this order so that each error names its own source.
  YAML::Node camera = loadYamlFile(p.camera_file);
  std::string source = p.camera_file;
  for (const std::string& file : p.camera_overrides)
  {
    const YAML::Node section = yamlMember(loadYamlFile(file), "camera");
    if (section.IsDefined() && !section.IsNull())
      camera = mergeYaml(camera, section);
    source += " and " + file + "'s camera section";
  }
  camera = cameraConfigToYaml(cameraConfigFromYaml(camera, source));
  for (const char* section : { "mount", "plant" })
  {
    const YAML::Node over = yamlMember(ns, section);
    if (over.IsDefined() && !over.IsNull())
      for (auto it = over.begin(); it != over.end(); ++it)
        camera[section][it->first.Scalar()] = it->second;
  }
  p.mount_and_plant = cameraConfigFromYaml(camera, context);
  return p;
}

std::string GoalDetectorNodeParams::describe() const
{
  YAML::Node all(YAML::NodeType::Map);
  all["detector"] = detector;
  if (detector == "learned")
    all["weights"] = weights;
  all["camera_file"] = camera_file;
  all["camera_overrides"] = camera_overrides;
  const YAML::Node camera = cameraConfigToYaml(mount_and_plant);
  all["mount"] = camera["mount"];
  all["plant"] = camera["plant"];
  all["queue_size"] = queue_size;
  YAML::Emitter out;
  out << all;
  return out.c_str();
}

std::unique_ptr<GoalDetector> makeGoalDetector(const GoalDetectorNodeParams& params)
{
  if (params.detector == "colour")
    return std::make_unique<ColourGoalDetector>();
  if (params.detector == "learned")
  {
    try
    {
      return std::make_unique<LearnedGoalDetector>(LearnedGoalDetector::load(params.weights));
    }
    catch (const std::runtime_error& e)
    {
      throw ConfigError("goal_detector_node: key 'weights': value '" + params.weights +
                        "' is invalid: expected a learned goal detector's weights file (" + e.what() + ")");
    }
  }
  throw unknownNameError("goal_detector_node: key 'detector'", "detector", params.detector, goalDetectorNames());
}

}  // namespace snake_ddqn
