// The parameters of train_node and evaluate_node, read from the YAML form of the node's private namespace.
// ROS-free (the nodes convert rosparam values with xmlRpcToYaml first), so that it is unit-tested without a
// master and shares every check with the shipped config files.
#ifndef SNAKE_DDQN_ROS_NODE_PARAMS_H
#define SNAKE_DDQN_ROS_NODE_PARAMS_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "snake_ddqn/rl/agent_config.h"
#include "snake_ddqn/common/config_reader.h"  // mergeYaml
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/snake_task.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// Where a node finds its shipped files when no parameter says otherwise.
struct NodeDefaults
{
  /// The package's config/ (snake.yaml, gaits.yaml, task.yaml, ddqn.yaml, terrains.yaml).
  std::string config_dir;
  std::string default_checkpoint;  ///< the package's models/best.pt
};

/// What both nodes read. Sections snake, gaits, task, agent and training are the shipped files
/// <config_dir>/{snake,gaits,task,ddqn}.yaml with the namespace's sections of the same name merged over them
/// (agent and training are the two sections of ddqn.yaml).
struct CommonNodeParams
{
  std::string config_dir;        ///< ~config_dir
  std::string terrains_file;     ///< ~terrains_file (default <config_dir>/terrains.yaml)
  std::string terrain_name;      ///< ~terrain
  TerrainConfig terrain;         ///< the definition of terrain_name in terrains_file
  SnakeConfig snake;             ///< ~snake over snake.yaml
  GaitConfig gaits;              ///< ~gaits over gaits.yaml
  TaskConfig task;               ///< ~task over task.yaml
  AgentConfig agent;             ///< ~agent over ddqn.yaml's agent
  TrainingConfig training;       ///< ~training over ddqn.yaml's training
  std::string output_dir;        ///< ~output_dir, made absolute
  double publish_rate = 10.0;    ///< ~publish_rate: pose, markers and TF at most this often [Hz wall]; 0 = never
  double real_time_factor = 0.0; ///< ~real_time_factor: simulated / wall time; 0 = as fast as possible
  /// ~wait_for_subscribers: before the first episode, wait up to this long [s wall] for a subscriber to the
  /// node's main topic (training/progress or evaluation/episode), so that none of its messages is lost;
  /// 0 = start at once.
  double wait_for_subscribers = 0.0;

  /// Every value in effect: the node parameters, then the sections (as merged and validated) and the terrain.
  YAML::Node effective;
  /// `effective` as YAML text, for the one log message of the values in effect.
  std::string describe() const;
};

/// train_node: trains on ~terrain, writes checkpoints and CSV logs to ~output_dir (= training.output_dir).
struct TrainNodeParams : CommonNodeParams
{
  bool resume = false;            ///< ~resume: continue from <output_dir>/latest.pt
  std::string resume_checkpoint;  ///< <output_dir>/latest.pt when resume (checked to exist)
};

/// evaluate_node: ~episodes of ~policy on ~terrain with ~seed.
struct EvaluateNodeParams : CommonNodeParams
{
  int episodes = 50;                    ///< ~episodes
  std::uint64_t seed = 2021;            ///< ~seed: episode i resets with episodeSeed(seed, i)
  std::string policy = "checkpoint";    ///< ~policy: checkpoint | heuristic | random
  std::string checkpoint;               ///< ~checkpoint (checked to exist when policy is checkpoint)
  double heuristic_threshold = 15.0;    ///< ~heuristic_threshold: dead band of the heuristic [deg]
};

/// Reads and validates train_node's private namespace `ns` (a mapping, or null when empty). `ns_name`
/// (e.g. "/train_node") names it in errors, which say "~<key>" and what was expected. Throws ConfigError
/// for a wrong type, an out-of-range value, an unknown key, an unknown terrain, a missing file.
TrainNodeParams trainNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name, const NodeDefaults& defaults);
/// The same for evaluate_node.
EvaluateNodeParams evaluateNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_NODE_PARAMS_H
