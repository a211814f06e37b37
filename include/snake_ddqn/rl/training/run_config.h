// A run's whole configuration assembled in one place, for both nodes and every tool: the shipped (or a
// user's) config directory, the terrains file and terrain, override files and a mapping of further overrides
// (rosparam), merged once, validated once, and the values in effect as one YAML document.
#ifndef SNAKE_DDQN_RL_RUN_CONFIG_H
#define SNAKE_DDQN_RL_RUN_CONFIG_H

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/rl/terrain/terrain_randomisation.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// The sections an override (a file or the `overrides` mapping) may hold: snake, gaits, task (merged over
/// snake.yaml, gaits.yaml, task.yaml), agent, training (over the two sections of ddqn.yaml), terrains (a
/// mapping of terrain names to contact parameters, merged over the terrains file's `terrains:`) and
/// terrain_randomisation (no base file: off unless an override gives ranges; config/randomised.yaml) and
/// navigation (merged over navigation.yaml; config/planner.yaml switches the planner on) and camera (merged over
/// camera.yaml).
extern const std::vector<std::string> kRunSections;

/// The help text of every program's --model option (RunSources::model).
inline constexpr const char* kModelOptionHelp =
    "physics model: a name in config/models/ (box_120hz, the default; box_240hz, the previous one;\n"
    "      box_120hz_kp05, the default with softer servos) or a file";

/// Where a run's configuration comes from. Merge order: the base files, each override file in turn, then
/// `overrides`.
struct RunSources
{
  /// snake.yaml, gaits.yaml, task.yaml, ddqn.yaml, terrains.yaml, navigation.yaml and camera.yaml (either
  /// absent: its defaults, the planner or the camera off); made absolute.
  std::string config_dir;
  /// A base file in place of <config_dir>/<name>, by name ("snake.yaml", "gaits.yaml", "task.yaml",
  /// "ddqn.yaml"); e.g. snake_probe --snake FILE.
  std::map<std::string, std::string> files;
  std::string terrains_file;  ///< "" = <config_dir>/terrains.yaml
  std::string obstacles_file;  ///< the obstacle layouts; "" = <config_dir>/obstacles.yaml
  std::string obstacles_file_context;  ///< prefixes an error about `obstacles_file` or task.obstacles
  /// The physics model: a name of <config_dir>/models/ (e.g. "box_240hz", the previous model) or a YAML file
  /// holding some of the sections snake and gaits, merged over the base files before the override files;
  /// "" = the base files as they are.
  std::string model;
  std::string model_context;  ///< prefixes an error about `model`, like terrains_file_context
  std::string terrain = "mud";  ///< the terrain of the run (the paper trains on mud); "" = none selected
  std::vector<std::string> override_files;  ///< YAML files holding some of kRunSections
  YAML::Node overrides;           ///< a mapping holding some of kRunSections (a node's rosparam), merged last
  std::string overrides_source;   ///< names `overrides` in errors, e.g. "rosparam /train_node"
  /// Prefixes an error about `terrains_file` or `terrain` (e.g. "rosparam /train_node: key 'terrain'");
  /// "" = the error as the terrain library words it.
  std::string terrains_file_context;
  std::string terrain_context;
};

/// Everything a run uses, validated.
struct RunConfig
{
  std::string config_dir;     ///< absolute
  std::string terrains_file;  ///< absolute
  std::string obstacles_file;  ///< absolute; read only when task.obstacles is a layout
  std::string model_file;     ///< absolute; "" when no model was selected
  std::string terrain_name;   ///< "" when none was selected
  SnakeConfig snake;
  GaitConfig gaits;
  TaskConfig task;
  AgentConfig agent;
  TrainingConfig training;
  TerrainLibrary terrains;  ///< every terrain of terrains_file, with the overrides' terrains section
  TerrainConfig terrain;    ///< terrains.get(terrain_name) when a terrain was selected
  /// Training episodes' terrains drawn around `terrain` (checked against it when a terrain was selected);
  /// no ranges = every episode on `terrain`, the paper's protocol.
  TerrainRandomisation terrain_randomisation;
  /// task.obstacles from obstacles_file, checked against the arena and the snake (checkLayout); none when
  /// task.obstacles is "none".
  std::optional<ObstacleLayout> obstacle_layout;
  /// The map and the plan the task steers by (navigation.enabled); off: the paper's beta towards the goal.
  NavigationConfig navigation;
  /// The camera on the head and the plant at the goal (camera.enabled); off: no frames.
  CameraConfig camera;

  /// The values in effect: config_dir, terrains_file, obstacles_file, model_file, terrain, then each section as
  /// read (every field, the defaults included), terrain_randomisation, terrain_definition, obstacle_layout,
  /// navigation and camera.
  YAML::Node effective() const;
  /// effective() as YAML text, for the one log message of the values in effect.
  std::string describe() const;
};

/// Loads, merges and validates the run that `sources` describe. Throws ConfigError naming the file (or
/// override) and the key for the first bad value, an unknown section or key, a missing file, an unknown
/// terrain.
RunConfig loadRunConfig(const RunSources& sources);

/// For programs that evaluate on the terrains they are given: throws ConfigError "<context>: key
/// 'terrain_randomisation': ..." when `run` has ranges (a training option; never silently ignored).
void requireFixedTerrain(const RunConfig& run, const std::string& context);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_RUN_CONFIG_H
