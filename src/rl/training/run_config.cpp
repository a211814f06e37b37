#include "snake_ddqn/rl/training/run_config.h"

#include <algorithm>
#include <filesystem>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
const std::vector<std::string> kRunSections = { "snake",    "gaits",    "task",
                                                "agent",    "training", "terrains",
                                                "terrain_randomisation", "navigation",
                                                "camera" };

namespace
{
std::string absolutePath(const std::string& path)
{
  return std::filesystem::absolute(path).lexically_normal().string();
}

/// One layer of overrides: its mapping and the name of its section `s` in errors.
struct OverrideLayer
{
  YAML::Node root;
  std::string name;  ///< a file path, or e.g. "rosparam /train_node"
  bool is_file = true;

  std::string sectionName(const std::string& section) const
  {
    return is_file ? name + ": " + section : name + "/" + section;
  }
};

/// A base file with the given sections of every layer merged over it, in order. `wrap` nests each layer's
/// section under that key first (the sections agent and training are top-level keys of ddqn.yaml; the
/// terrains section is the terrains file's `terrains:`). `source` receives the file and what was merged.
YAML::Node layered(const std::string& path, const std::vector<std::string>& sections,
                   const std::vector<OverrideLayer>& layers, bool wrap, std::string& source)
{
  YAML::Node merged = loadYamlFile(path);
  std::string over_names;
  for (const OverrideLayer& layer : layers)
  {
    YAML::Node over(YAML::NodeType::Map);
    bool any = false;
    for (const std::string& section : sections)
    {
      const YAML::Node value = yamlMember(layer.root, section);
      if (!value.IsDefined())
        continue;
      if (wrap)
        over.force_insert(section, value);
      else
        over = value;
      over_names += (over_names.empty() ? "" : " and ") + layer.sectionName(section);
      any = true;
    }
    if (any)
      merged = mergeYaml(merged, over);
  }
  source = path + (over_names.empty() ? "" : " with " + over_names + " over it");
  return merged;
}

/// Section `section` of every layer merged in order, without a base file (undefined when no layer has it);
/// `source` receives the layers' names.
YAML::Node layeredWithoutBase(const std::string& section, const std::vector<OverrideLayer>& layers,
                              std::string& source)
{
  YAML::Node merged;
  for (const OverrideLayer& layer : layers)
  {
    const YAML::Node value = yamlMember(layer.root, section);
    if (!value.IsDefined())
      continue;
    merged = merged.IsDefined() ? mergeYaml(merged, value) : YAML::Clone(value);
    source += (source.empty() ? "" : ", then ") + layer.sectionName(section);
  }
  return merged;
}

std::string baseFile(const RunSources& sources, const std::string& config_dir, const std::string& name)
{
  const auto it = sources.files.find(name);
  return it != sources.files.end() ? it->second : config_dir + "/" + name;
}

/// Section `section` over <config_dir>/<section>.yaml (or the file `sources` names instead), read by `fromYaml`;
/// without that file, the section's defaults with the layers' sections merged over them.
template <class Config>
Config optionalSection(const RunSources& sources, const std::string& config_dir, const std::string& section,
                       const std::vector<OverrideLayer>& layers,
                       Config (*fromYaml)(const YAML::Node&, const std::string&))
{
  std::string source;
  const std::string file = baseFile(sources, config_dir, section + ".yaml");
  if (std::filesystem::is_regular_file(file))
    return fromYaml(layered(file, { section }, layers, false, source), source);
  const YAML::Node over = layeredWithoutBase(section, layers, source);
  return fromYaml(over.IsDefined() ? over : YAML::Node(YAML::NodeType::Map),
                  source.empty() ? section + " (defaults)" : source);
}

/// The file of a physics model given by name (a file of <config_dir>/models/) or by path ("" = none).
std::string modelFile(const std::string& config_dir, const std::string& model)
{
  if (model.empty())
    return "";
  namespace fs = std::filesystem;
  const bool is_path = model.find('/') != std::string::npos || fs::path(model).extension() == ".yaml";
  if (is_path)
  {
    if (!fs::is_regular_file(model))
      throw ConfigError("model file '" + model + "' does not exist: expected a YAML file with sections snake and "
                        "gaits, or the name of a model in " + config_dir + "/models/");
    return absolutePath(model);
  }
  const std::string file = config_dir + "/models/" + model + ".yaml";
  if (fs::is_regular_file(file))
    return file;
  std::vector<std::string> names;
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(config_dir + "/models", ignored))
    if (entry.path().extension() == ".yaml")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  const std::string near = closestMatch(model, names);
  throw ConfigError("unknown model '" + model + "': expected one of " + describeChoices(names) + " (files in " +
                    config_dir + "/models/) or a YAML file" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

/// Rethrows a ConfigError with `context` in front of it (when there is one).
template <class F>
auto withContext(const std::string& context, F f) -> decltype(f())
{
  try
  {
    return f();
  }
  catch (const ConfigError& e)
  {
    if (context.empty())
      throw;
    throw ConfigError(context + ": " + e.what());
  }
}
}  // namespace

RunConfig loadRunConfig(const RunSources& sources)
{
  if (sources.config_dir.empty())
    throw ConfigError("no config directory given: expected the directory of snake.yaml, gaits.yaml, task.yaml, "
                      "ddqn.yaml and terrains.yaml");
  RunConfig run;
  run.config_dir = absolutePath(sources.config_dir);
  run.terrains_file =
      absolutePath(sources.terrains_file.empty() ? run.config_dir + "/terrains.yaml" : sources.terrains_file);
  run.terrain_name = sources.terrain;
  run.obstacles_file =
      absolutePath(sources.obstacles_file.empty() ? run.config_dir + "/obstacles.yaml" : sources.obstacles_file);

  // The model, then the overrides, each checked for unknown sections before anything is merged.
  std::vector<OverrideLayer> layers;
  run.model_file = withContext(sources.model_context, [&] { return modelFile(run.config_dir, sources.model); });
  if (!run.model_file.empty())
  {
    layers.push_back({ loadYamlFile(run.model_file), run.model_file, true });
    ConfigReader known(layers.back().root, run.model_file + " (a physics model: sections snake and gaits)");
    known.child("snake");
    known.child("gaits");
    known.finish();
  }
  for (const std::string& file : sources.override_files)
    layers.push_back({ loadYamlFile(file), file, true });
  if (sources.overrides.IsDefined() && !sources.overrides.IsNull())
    layers.push_back({ sources.overrides, sources.overrides_source, false });
  for (const OverrideLayer& layer : layers)
  {
    ConfigReader known(layer.root, layer.name);
    for (const std::string& section : kRunSections)
      known.child(section);
    known.finish();
  }

  std::string source;
  YAML::Node merged = layered(baseFile(sources, run.config_dir, "snake.yaml"), { "snake" }, layers, false, source);
  run.snake = snakeConfigFromYaml(merged, source);
  merged = layered(baseFile(sources, run.config_dir, "gaits.yaml"), { "gaits" }, layers, false, source);
  run.gaits = gaitConfigFromYaml(merged, source);
  merged = layered(baseFile(sources, run.config_dir, "task.yaml"), { "task" }, layers, false, source);
  run.task = taskConfigFromYaml(merged, source);
  merged = layered(baseFile(sources, run.config_dir, "ddqn.yaml"), { "agent", "training" }, layers, true, source);
  ddqnConfigFromYaml(merged, source, run.agent, run.training);

  run.terrains = withContext(sources.terrains_file_context, [&] {
    std::string terrains_source;
    const YAML::Node root = layered(run.terrains_file, { "terrains" }, layers, true, terrains_source);
    return TerrainLibrary::fromYaml(root, terrains_source);
  });
  if (!run.terrain_name.empty())
    run.terrain = withContext(sources.terrain_context, [&] { return run.terrains.get(run.terrain_name); });

  std::string randomisation_source;
  const YAML::Node randomisation = layeredWithoutBase("terrain_randomisation", layers, randomisation_source);
  run.terrain_randomisation = terrainRandomisationFromYaml(randomisation, randomisation_source);
  if (run.terrain_randomisation.enabled() && !run.terrain_name.empty())
    checkTerrainRandomisation(run.terrain_randomisation, run.terrain, randomisation_source);

  // navigation.yaml and camera.yaml are optional in a config directory: without them the defaults (the planner
  // and the camera off) are the base.
  run.navigation = optionalSection(sources, run.config_dir, "navigation", layers, navigationConfigFromYaml);
  run.camera = optionalSection(sources, run.config_dir, "camera", layers, cameraConfigFromYaml);
  checkGoalSensing(run.task, run.camera.enabled, run.navigation.enabled);

  if (run.task.hasObstacles())
    run.obstacle_layout = withContext(sources.obstacles_file_context, [&] {
      ObstacleLayout layout = ObstacleLayoutLibrary::load(run.obstacles_file).get(run.task.obstacles);
      checkLayout(layout, run.task.arena(), run.snake.bodyLength(), run.task.reachabilityGrid());
      return layout;
    });
  return run;
}

YAML::Node RunConfig::effective() const
{
  YAML::Node node(YAML::NodeType::Map);
  node["config_dir"] = config_dir;
  node["terrains_file"] = terrains_file;
  node["obstacles_file"] = obstacles_file;
  node["model_file"] = model_file;
  node["terrain"] = terrain_name;
  node["snake"] = snakeConfigToYaml(snake);
  node["gaits"] = gaitConfigToYaml(gaits);
  node["task"] = taskConfigToYaml(task);
  const YAML::Node ddqn = YAML::Load(ddqnConfigToYaml(agent, training));
  node["agent"] = ddqn["agent"];
  node["training"] = ddqn["training"];
  node["terrain_randomisation"] = terrainRandomisationToYaml(terrain_randomisation);
  if (!terrain_name.empty())
    node["terrain_definition"] = terrainToYaml(terrain);
  if (obstacle_layout)
    node["obstacle_layout"] = obstacleLayoutToYaml(*obstacle_layout);
  node["navigation"] = navigationConfigToYaml(navigation);
  node["camera"] = cameraConfigToYaml(camera);
  return node;
}

void requireFixedTerrain(const RunConfig& run, const std::string& context)
{
  if (run.terrain_randomisation.enabled())
    throw ConfigError(context + ": key 'terrain_randomisation': " + run.terrain_randomisation.describe() +
                      " given: expected none (terrain randomisation is a training option; this program "
                      "evaluates on the terrains it is given)");
}

std::string RunConfig::describe() const
{
  YAML::Emitter out;
  out << effective();
  return out.c_str();
}

}  // namespace snake_ddqn
