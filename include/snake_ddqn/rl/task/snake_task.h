// The paper's task: reach a random goal in an obstacle-free 4 x 6 m arena, state from beta (Eq. 8-11),
// reward Eq. 12; and the obstacle task: the same among the obstacles of a layout, seen by a range sensor.
#ifndef SNAKE_DDQN_RL_SNAKE_TASK_H
#define SNAKE_DDQN_RL_SNAKE_TASK_H

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/rl/navigation/navigator.h"
#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/rl/task/detection_channel.h"
#include "snake_ddqn/rl/task/environment.h"
#include "snake_ddqn/rl/task/observation_builder.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_simulator.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/rl/terrain/terrain_randomisation.h"

namespace snake_ddqn
{
/// SnakeTask implements Environment on the Bullet snake: one step executes one gait for
/// GaitConfig::action_duration. The step limit (truncation) is the trainer's, not the task's.
class SnakeTask : public Environment
{
public:
  SnakeTask(const TaskConfig& task, const SnakeConfig& snake, const GaitConfig& gaits, const TerrainConfig& terrain);

  /// Start: uniform head position inside the arena (start_margin from the edges) and uniform heading;
  /// goal: uniform inside the arena at least min_goal_distance from the head (rejection sampling, all
  /// draws from a std::mt19937_64 seeded with `seed`). With a terrain randomisation, the episode's ground is
  /// drawTerrain(randomisation, the constructor's terrain, seed); the start and goal stay the same.
  /// With a random obstacle layout and arena_walls, a start whose tail would lie within 0.1 m of the arena's
  /// edge is redrawn (then the goal). With an obstacle layout: a named map's start and goal instead, each moved by up to map_start_jitter
  /// (the heading by map_heading_jitter) from the seed's own stream; then the episode's obstacles,
  /// drawLayout(layout, seed) (a random layout clear of that start and goal) and, with arena_walls, the
  /// arena's walls after them. Returns the first observation.
  Observation reset(std::uint64_t seed) override;
  /// The obstacles of every episode from the next reset() on (none: the paper's empty arena). Throws
  /// ConfigError (checkLayout) for a layout that does not fit this task's arena and snake.
  void setObstacleLayout(const std::optional<ObstacleLayout>& layout);
  /// Draws every episode's ground from `randomisation` around the constructor's terrain from the next
  /// reset() on (no ranges: that terrain). Throws ConfigError (checkTerrainRandomisation) for ranges that can
  /// give an invalid terrain.
  void setTerrainRandomisation(const TerrainRandomisation& randomisation);
  /// From the next reset() on, with navigation.enabled: every reset and action puts the head's scan into a
  /// map, plans from the head to the goal when needed and takes beta (the observation's, the reward's and
  /// info()'s) towards the plan's lookahead point (navigator.h: the goal itself without a plan, a point to the
  /// side during a recovery); the episode still ends within goal_radius of the goal. Off (the default): the
  /// paper's beta towards the goal, bit for bit. Throws ConfigError for a config its validate() refuses.
  void setNavigation(const NavigationConfig& navigation);
  /// From the next reset() on, with camera.enabled: the world shows the plant at the goal (SnakeWorld::setPlant)
  /// and the camera on the head renders one frame after the reset and after every valid action, when the
  /// head's pose is read for beta (the action's end); cameraFrame() holds it. Rendering
  /// only reads the world: the physics, the observations and the rewards are those without the camera. Off
  /// (the default): no plant, no frame. Throws ConfigError for a config its validate() refuses.
  void setCamera(const CameraConfig& camera);
  /// The detector of goal_sensing camera (null: the classical ColourGoalDetector, the default); a learned one
  /// from agent/ is injected here by the tools. Used from the next reset() on.
  void setGoalDetector(std::shared_ptr<const GoalDetector> detector);
  /// With goal_sensing camera, what the detector found in the last frame, before latency and drops.
  const GoalDetection& lastDetection() const { return detection_; }
  /// The camera's frame of the last reset or valid step; null with the camera off.
  const CameraFrame* cameraFrame() const { return camera_ ? &frame_ : nullptr; }
  /// The camera in use; null when off.
  const CameraConfig* camera() const { return camera_ ? &*camera_ : nullptr; }
  /// Called with each frame as soon as it is taken (display).
  void setCameraFrameObserver(std::function<void(const CameraFrame&)> observer)
  {
    frame_observer_ = std::move(observer);
  }
  /// Executes gait `action` (0..2, GaitConfig order). terminated: the head ended within goal_radius of the
  /// goal (reward goal_reward); otherwise reward -1 - |beta / beta_penalty_scale| (beta the simulator's, also
  /// with goal_sensing camera: the environment's reward, as the paper's; only the observation is the camera's); failed: the physics blew
  /// up (the episode must end; reward is the non-terminal one). collided: a link touched an obstacle after
  /// one of the action's physics steps; the reward then loses collision_penalty, and with
  /// terminate_on_contact the episode ends (terminated and ended_by_contact, unless the goal was reached).
  /// Throws std::out_of_range for a bad action.
  StepResult step(int action) override;
  Observation observe() const override;
  /// observation paper: one code, the beta bin (Eq. 10), encoded as Eq. 11 in 6 equal rows.
  /// observation history: six codes, each row encoded as Eq. 11 (BinRowsEncoder): rows 0-2 the beta bin;
  /// row 3 the head's advance towards the goal in the last step, 60 + round(advance / 5 mm); row 4 the
  /// last action, 20, 60 or 100 for gait 0, 1, 2 (0 before the first); row 5 the change of beta in the
  /// last step, 60 + round(change / 1 deg). Codes clamped to 0..120. Worked example: beta -6.5 deg (bin 57)
  /// after gait 1 advanced the head 4.2 cm towards the goal and turned beta from -10.1 to -6.5 deg:
  /// {57, 57, 57, 68, 60, 64}.
  /// observation obstacles: the beta bin and the range sensor's nearness now and one step before
  /// (obstacle_observation.h, with its worked example).
  /// goal_sensing camera, observation paper: rows 0-2 the bin of the last bearing the detection channel
  /// delivered, rows 3-5 its age (ObservationBuilder, with its worked example); observation obstacles: that bin
  /// and age beside the two nearness rows in 8 rows (ObstacleCameraEncoder). After the reset and after
  /// each valid action the frame goes to the goal detector, its detection through the DetectionChannel
  /// (latency, drops; the drops drawn from the reset's seed); setCamera must have enabled the camera and the
  /// planner be off (reset() throws ConfigError, checkGoalSensing).
  std::shared_ptr<const ObservationEncoder> encoder() const override;
  int actionCount() const override { return kGaitCount; }
  /// Simulated time, beta, distance to the goal, the episode's terrain, (with obstacles, observation
  /// obstacles or the planner) the range sensor's reading and (with the planner) the local goal and counts.
  EnvironmentInfo info() const override;
  GoalSensing goalSensing() const override { return config_.goal_sensing; }
  /// reset() rebuilds the Bullet world from scratch: a replay repeats the physics bit for bit (tested).
  bool deterministicReplay() const override { return true; }
  /// "goal_sensing: simulator" for the simulator's beta; with goal_sensing camera a mapping of goal_sensing,
  /// the camera (cameraConfigToYaml without `enabled`: size, field of view, range, mount, plant) and the
  /// detector (GoalDetector::describe): a policy trained to see through one camera and detector is loaded only
  /// with the same. Latency and drops are not recorded: they are the conditions a policy is evaluated under.
  std::string sensingRecord() const override;

  /// The head's pose in the arena, from the simulator.
  HeadPose headPose() const;
  /// The goal as the head sees it now (sightGoal of the head pose and the goal): whether it is reached.
  GoalSighting goalSighting() const;
  /// What beta is taken towards as the head sees it now: the goal, or with the planner the local goal (the
  /// observation's and the reward's source).
  GoalSighting steeringSighting() const;
  double beta() const;  ///< [deg] in [-180, 180], of steeringSighting()
  double goalX() const { return goal_x_; }  ///< [m]
  double goalY() const { return goal_y_; }  ///< [m]
  double distanceToGoal() const;            ///< head to goal [m]
  double simTime() const;                   ///< simulated time since the last reset [s]
  const SnakeSimulator& simulator() const { return simulator_; }
  /// The episode's world for a caller that drives the joints itself instead of step() (the robot stand-in:
  /// a controller's joint targets in, physics steps, the pose out); observe() and info() then lag behind it.
  SnakeWorld& worldForExternalControl() { return simulator_.world(); }
  const TaskConfig& config() const { return config_; }
  /// Called after every physics step of an action (display, throttled by the caller).
  void setPhysicsStepObserver(std::function<void(const SnakeWorld&)> observer) { observer_ = std::move(observer); }

  /// The map and plan with the planner on (null: off).
  const Navigator* navigator() const { return navigator_.get(); }

  /// The range sensor is read with observation obstacles, when the episode has obstacles, or for the planner.
  bool usesRangeSensor() const;

private:
  void readRangeSensor();
  /// Renders frame_ with the camera on.
  void takeFrame();
  /// goal_sensing camera: detects the goal in frame_ and passes it through the channel.
  /// The detector set by setGoalDetector, else a ColourGoalDetector made here.
  const GoalDetector& goalDetector() const;
  std::optional<double> detectedBearing();

  TaskConfig config_;
  SnakeSimulator simulator_;
  TerrainConfig base_terrain_;
  TerrainRandomisation randomisation_;
  std::optional<ObstacleLayout> layout_;
  double goal_x_ = 0.0;
  double goal_y_ = 0.0;
  /// The observation from the sightings and scans of the valid steps (the last one kept after a blow-up).
  ObservationBuilder observations_;
  std::vector<double> ranges_;     ///< the range sensor after the last valid step [m] (usesRangeSensor)
  std::function<void(const SnakeWorld&)> observer_;
  std::unique_ptr<Navigator> navigator_;  ///< with navigation.enabled
  std::optional<CameraConfig> camera_;    ///< with camera.enabled
  CameraFrame frame_;                     ///< the camera's last frame
  std::function<void(const CameraFrame&)> frame_observer_;
  /// goal_sensing camera; made on first use (goalDetector), hence mutable
  mutable std::shared_ptr<const GoalDetector> detector_;
  DetectionChannel detection_channel_;
  GoalDetection detection_;      ///< the detector's result on the last frame
  double reward_beta_deg_ = 0.0;  ///< the simulator's steering beta of the last valid state [deg]
};

/// The encoder of `task`'s observation (SnakeTask::encoder): what a policy of that task is loaded with.
std::shared_ptr<const ObservationEncoder> observationEncoder(const TaskConfig& task);

/// The sensing record (SnakeTask::sensingRecord) of goal sensing `sensing`, with camera sensing of `camera` and
/// `detector` (each left out when null): the one text a policy's record is compared with, e.g.
/// "goal_sensing: simulator" for the simulator's beta (the robot controller's, which refuses the camera).
std::string sensingRecordOf(GoalSensing sensing, const CameraConfig* camera = nullptr,
                            const GoalDetector* detector = nullptr);

/// The environment of `run`: its task on its terrain among its obstacle layout's obstacles, steered by its
/// navigation.
std::unique_ptr<SnakeTask> makeTask(const RunConfig& run);
/// The training environment of `run`: makeTask, each episode's ground drawn from its terrain_randomisation
/// (none: the terrain itself).
std::unique_ptr<SnakeTask> makeTrainingTask(const RunConfig& run);
/// The environment of its validations (TrainingConfig::model_selection VALIDATION): a second training task,
/// so that validating leaves the training's episodes as they were. Null with the paper's selection.
std::unique_ptr<SnakeTask> makeValidationTask(const RunConfig& run);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_SNAKE_TASK_H
