// The paper's task parameters (config/task.yaml): arena, goal and reward.
#ifndef SNAKE_DDQN_RL_TASK_CONFIG_H
#define SNAKE_DDQN_RL_TASK_CONFIG_H

#include <string>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"
#include "snake_ddqn/rl/task/goal_sensing.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// What the agent observes (TaskConfig::observation).
enum class TaskObservation
{
  PAPER,    ///< Eq. 10-11: the beta bin in all 6 rows
  HISTORY,  ///< the beta bin in rows 0-2; the last step's advance, action and change of beta in rows 3-5
  OBSTACLES,  ///< the beta bin in rows 0-2; the range sensor's nearness by bearing in rows 3-4, the last
              ///< step's in row 5 (obstacle_observation.h)
};
/// "paper", "history", "obstacles"
const char* taskObservationName(TaskObservation observation);

/// How camera sensing delivers detections (TaskConfig::camera_sensing): late by a number of actions, some lost.
/// Which goal detector camera sensing runs (CameraSensingConfig::detector).
enum class GoalDetectorKind
{
  COLOUR,   ///< the classical ColourGoalDetector (rl/perception), the default
  LEARNED,  ///< the learned LearnedGoalDetector (agent/perception): a program linked with the agent layer
            ///< installs it (installGoalDetector); others refuse it at the task's reset
};
/// "colour", "learned"
const char* goalDetectorKindName(GoalDetectorKind kind);

struct CameraSensingConfig
{
  /// The observation after action t uses the detection of the frame of action t - latency [actions]; before
  /// that frame exists the goal reads "not seen".
  int latency = 0;
  /// Each frame's detection is lost (reads "not seen") with this probability [1], drawn from the episode
  /// seed's own generator stream.
  double drop_probability = 0.0;
  GoalDetectorKind detector = GoalDetectorKind::COLOUR;
  /// The learned detector's weights file; "" = the package's models/goal_detector.pt (next to the config
  /// directory); a relative path is taken from the working directory.
  std::string detector_weights;
};

/// config/task.yaml (or the `task` section of the node parameters).
struct TaskConfig
{
  double arena_length = 6.0;         ///< along x [m]; the arena spans [-length/2, length/2]
  double arena_width = 4.0;          ///< along y [m]; the arena spans [-width/2, width/2]
  double goal_radius = 1.0;          ///< head within this distance of the goal ends the episode [m]
  double min_goal_distance = 2.0;    ///< start-to-goal distance at reset at least this [m]
  double start_margin = 0.5;         ///< start and goal kept this far inside the arena edge [m]
  double goal_reward = 100.0;        ///< Eq. 12, terminal
  double beta_penalty_scale = 20.0;  ///< Eq. 12: -1 - |beta / scale| with beta [deg]
  /// The paper's state, or one that also shows what the last action did (snake_task.h), which lets a policy
  /// tell the terrain's gait speeds apart.
  TaskObservation observation = TaskObservation::PAPER;
  /// The obstacle layout of every episode: a name in the obstacle layouts file (config/obstacles.yaml), or
  /// "none" (the paper's empty arena).
  std::string obstacles = "none";
  double collision_penalty = 10.0;    ///< reward of each step in which a link touched an obstacle, subtracted
  bool terminate_on_contact = false;  ///< a step with a contact also ends the episode (a failure, not the goal)
  RangeSensorConfig range_sensor;     ///< the head's range sensor (observation obstacles, the avoider, snake/scan)
  /// A named map's start and goal move by up to this along x and y in each episode, drawn from its seed
  /// (the episodes of a map differ, as the paper's random ones do) [m].
  double map_start_jitter = 0.1;
  double map_heading_jitter = 10.0;  ///< ... and its start heading by up to this [deg]
  /// With obstacles, the arena's edge is walled (arenaWalls): without walls a policy went around a map's wall
  /// outside the arena.
  bool arena_walls = true;
  /// The source of the observation's beta: the simulator (the paper, the default) or the head camera's goal
  /// detector, which needs camera.enabled, observation paper or obstacles and the planner off (checkGoalSensing).
  GoalSensing goal_sensing = GoalSensing::SIMULATOR;
  CameraSensingConfig camera_sensing;  ///< used with goal_sensing camera

  bool hasObstacles() const { return obstacles != "none"; }
  ArenaBox arena() const { return { arena_length / 2.0, arena_width / 2.0 }; }
  /// The grid that checks a layout leaves the goal reachable: reached within goal_radius.
  ReachabilityGrid reachabilityGrid() const
  {
    ReachabilityGrid grid;
    grid.goal_radius = goal_radius;
    return grid;
  }

  /// Throws ConfigError when the goal cannot be placed (min_goal_distance longer than the usable arena's
  /// diagonal, margins wider than the arena), for camera_sensing out of range, and for goal_sensing camera
  /// with another observation than paper (the only encoding with rows left for "not seen" and the age).
  void validate() const;
};

/// Throws ConfigError when `task`'s goal_sensing cannot run with the other sections: camera sensing needs
/// `camera_enabled` (the frames it detects in) and the planner off (`navigation_enabled`: it plans towards the goal's
/// position, which camera sensing does not know). Nothing to check with the simulator's beta.
void checkGoalSensing(const TaskConfig& task, bool camera_enabled, bool navigation_enabled);

/// Reads a task mapping: the whole of `root` (config/task.yaml) with its keys at the top level.
/// Unknown keys are errors; every value is range-checked; then TaskConfig::validate.
TaskConfig taskConfigFromYaml(const YAML::Node& root, const std::string& source);
TaskConfig loadTaskConfig(const std::string& path);
/// The values in effect, in the layout of task.yaml.
YAML::Node taskConfigToYaml(const TaskConfig& config);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TASK_CONFIG_H
