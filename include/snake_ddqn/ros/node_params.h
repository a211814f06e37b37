// The parameters of train_node and evaluate_node, read from the YAML form of the node's private namespace.
// ROS-free (the nodes convert rosparam values with xmlRpcToYaml first), so that it is unit-tested without a
// master and shares every check with the shipped config files.
#ifndef SNAKE_DDQN_ROS_NODE_PARAMS_H
#define SNAKE_DDQN_ROS_NODE_PARAMS_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "snake_ddqn/rl/robot/joint_command.h"
#include "snake_ddqn/rl/robot/robot_controller.h"
#include "snake_ddqn/rl/task/evaluator.h"  // EvaluationConfig
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/lab_faults.h"

namespace snake_ddqn
{
/// Where a node finds its shipped files when no parameter says otherwise.
struct NodeDefaults
{
  /// The package's config/ (snake.yaml, gaits.yaml, task.yaml, ddqn.yaml, terrains.yaml).
  std::string config_dir;
  std::string default_checkpoint;  ///< the package's models/best.pt
  std::string models_dir;          ///< the package's models/ (the shipped policies and goal_detector.pt)
};

/// What both nodes read. The run (RunConfig, loadRunConfig) comes from ~config_dir, ~terrains_file (default
/// <config_dir>/terrains.yaml), ~terrain and the namespace's sections snake, gaits, task, agent, training and
/// terrains merged over the files of config_dir; the node-specific keys follow. Defaults are the structs'.
struct CommonNodeParams : RunConfig
{
  std::string output_dir;        ///< ~output_dir, made absolute
  double publish_rate = 10.0;    ///< ~publish_rate: pose, markers and TF at most this often [Hz wall]; 0 = never
  double real_time_factor = 0.0; ///< ~real_time_factor: simulated / wall time; 0 = as fast as possible
  /// ~wait_for_subscribers: before the first episode, wait up to this long [s wall] for a subscriber to the
  /// node's main topic (training/progress or evaluation/episode), so that none of its messages is lost;
  /// 0 = start at once.
  double wait_for_subscribers = 0.0;
  /// ~world_frame: the fixed frame of every pose, marker and TF (REP 105's odom: the snake's start is not
  /// a map); ~base_frame: the head link, parent of the other links' frames (see linkFrame()).
  std::string world_frame = "odom";
  std::string base_frame = "base_link";
  /// ~publish_clock: publish /clock with the simulated time summed over episodes (SimClock) and stamp every
  /// message with it; one node only (use_sim_time:=true in the launch files).
  bool publish_clock = false;

  /// The node-specific values in effect (the run's are RunConfig::effective()).
  YAML::Node node_values{ YAML::NodeType::Map };
  /// Every value in effect as YAML text: the node parameters, then the run's sections and the terrain; for
  /// the one log message of the values in effect.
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
  EvaluateNodeParams() { output_dir = "results/eval"; }
  int episodes = EvaluationConfig().episodes;  ///< ~episodes
  std::uint64_t seed = EvaluationConfig().seed;  ///< ~seed: episode i resets with episodeSeed(seed, i)
  std::string policy = "checkpoint";    ///< ~policy: checkpoint | heuristic | random
  std::string checkpoint;               ///< ~checkpoint (default NodeDefaults::default_checkpoint; checked to
                                        ///< exist when policy is checkpoint)
  double heuristic_threshold = HeuristicPolicy::kDefaultThresholdDeg;  ///< ~heuristic_threshold_deg: dead band [deg]
};

/// snake_controller: a policy drives a robot (RobotController) from its pose and, for the obstacle model, its
/// scan, through standard ROS interfaces; the run's snake, gaits and task are the policy's training's.
struct ControllerNodeParams : CommonNodeParams
{
  std::string policy = "checkpoint";  ///< ~policy: checkpoint | heuristic | avoider
  std::string checkpoint;             ///< ~checkpoint: a policy file (default NodeDefaults::default_checkpoint)
  double heuristic_threshold = HeuristicPolicy::kDefaultThresholdDeg;  ///< ~heuristic_threshold_deg [deg]
  std::string pose_source = "pose";   ///< ~pose_source: pose (geometry_msgs/PoseStamped on pose) | odometry
                                      ///< (nav_msgs/Odometry on odom) | tf (world_frame -> base_frame)
  std::string command_type = "trajectory";  ///< ~command_type: trajectory (trajectory_msgs/JointTrajectory on
                                            ///< joint_trajectory) | array (std_msgs/Float64MultiArray on joint_group_command)
  std::string tick = "joint_states";  ///< ~tick: joint_states (a command per sensor_msgs/JointState) | timer
                                      ///< (a command every physics time step of ROS time)
  double pose_wait = 0.05;            ///< ~pose_wait: at a decision, wait this long for its pose [s wall]
  RobotControllerConfig controller;   ///< ~goal_tolerance, ~max_actions, ~pose_timeout, ~pose_max_gap,
                                      ///< ~scan_max_age, ~joint_position_limit, ~joint_speed_limit
  std::vector<JointMapping> joints;   ///< ~joint_names, ~joint_signs, ~joint_offsets (default: the URDF's)
};
/// snake_robot_sim: the Bullet snake behind a robot's interfaces (joint targets in; joint_states, pose, scan,
/// /clock out), its episodes placed through ~reset_episode.
struct RobotSimNodeParams : CommonNodeParams
{
  /// ~mode: lockstep (one physics step per command: the robot's time stands still between commands, so a
  /// run is repeatable and as fast as the controller) | real_time (a step every time_step of wall time, with
  /// the latest command).
  std::string mode = "lockstep";
  std::vector<JointMapping> joints;   ///< ~joint_names, ~joint_signs, ~joint_offsets (the robot's joints)
  LabFaultsConfig faults;             ///< ~faults: a lab's faults on the pose stream and the servos; none by default
};
/// Reads and validates train_node's private namespace `ns` (a mapping, or null when empty). `ns_name`
/// (e.g. "/train_node") names it in errors, which say "~<key>" and what was expected. Throws ConfigError
/// for a wrong type, an out-of-range value, an unknown key, an unknown terrain, a missing file.
TrainNodeParams trainNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name, const NodeDefaults& defaults);
/// The same for evaluate_node.
EvaluateNodeParams evaluateNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults);
/// The same for snake_controller and snake_robot_sim.
ControllerNodeParams controllerNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                                  const NodeDefaults& defaults);
RobotSimNodeParams robotSimNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                              const NodeDefaults& defaults);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_NODE_PARAMS_H
