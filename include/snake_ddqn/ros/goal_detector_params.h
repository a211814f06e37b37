// goal_detector_node's parameters and the choice of its detector, read from the YAML form of the node's private
// namespace: ROS-free, unit-tested without a master.
#ifndef SNAKE_DDQN_ROS_GOAL_DETECTOR_PARAMS_H
#define SNAKE_DDQN_ROS_GOAL_DETECTOR_PARAMS_H

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/ros/node_params.h"  // NodeDefaults
#include "snake_ddqn/sim/camera.h"

namespace snake_ddqn
{
/// The detectors goal_detector_node can run, by ~detector name.
const std::vector<std::string>& goalDetectorNames();

/// goal_detector_node: a detector over any camera's Image + CameraInfo and registered depth image.
struct GoalDetectorNodeParams
{
  /// ~detector: one of goalDetectorNames() (colour: ColourGoalDetector; learned: LearnedGoalDetector)
  std::string detector = "colour";
  /// ~weights: the learned detector's file (default NodeDefaults::models_dir/goal_detector.pt); read with detector
  /// learned only. Its network takes images of the size it was trained on (160 x 120 for the shipped one).
  std::string weights;
  /// ~camera_file (default <config_dir>/camera.yaml, ~config_dir the package's config/): its mount and plant are
  /// the defaults of ~mount and ~plant; its image size and field of view are not used (the CameraInfo's are).
  std::string camera_file;
  /// ~camera_overrides: YAML files whose camera sections (if any) merge over camera_file's, later files winning,
  /// other sections ignored: the simulator's run files, so that the detector sees the mount it renders from.
  std::vector<std::string> camera_overrides;
  /// ~mount: {x, y, z [m], pitch [deg]} and ~plant: {radius, height [m]} (camera.yaml's keys, each optional) over
  /// the files', which a CameraInfo does not carry. Only mount and plant of this are used.
  CameraConfig mount_and_plant;
  /// ~queue_size: colour and depth images that wait for their partner of the same stamp, per stream [1]
  int queue_size = 5;

  /// Every value in effect as YAML text, for the one log message of them.
  std::string describe() const;
};

/// Reads and validates the private namespace `ns` (a mapping, or null when empty); `ns_name` (e.g.
/// "/goal_detector_node") names it in errors, which say the key, its value and what was expected. Throws
/// ConfigError for a wrong type, an out-of-range value, an unknown key or detector, a missing camera file.
GoalDetectorNodeParams goalDetectorNodeParamsFromYaml(const YAML::Node& ns, const std::string& ns_name,
                                                      const NodeDefaults& defaults);

/// The detector `params.detector` names (one of goalDetectorNames(); else ConfigError naming ~detector), the
/// learned one loaded from params.weights (ConfigError naming ~weights when it cannot be read). The one place a
/// new detector is added.
std::unique_ptr<GoalDetector> makeGoalDetector(const GoalDetectorNodeParams& params);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_GOAL_DETECTOR_PARAMS_H
