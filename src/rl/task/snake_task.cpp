#include "snake_ddqn/rl/task/snake_task.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/obstacles/obstacle_observation.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"

namespace snake_ddqn
{
namespace
{
/// The tail keeps this far from the arena's walls at the start [m]: the body's half width and some room.
constexpr double kWallClearance = 0.1;
/// The generator stream of an episode seed that moves a map's start and goal (terrain: 1, layout: 2).
constexpr std::uint64_t kMapJitterStream = 3;

}  // namespace

SnakeTask::SnakeTask(const TaskConfig& task, const SnakeConfig& snake, const GaitConfig& gaits,
                     const TerrainConfig& terrain)
  : config_((task.validate(), task))
  , simulator_(snake, gaits, terrain)
  , base_terrain_(terrain)
  , observations_(task.observation, task.range_sensor, task.goal_sensing)
  , detection_channel_(task.camera_sensing)
{
  if (static_cast<int>(gaits.gaits.size()) != kGaitCount)
    throw ConfigError("SnakeTask: the gait config defines " + std::to_string(gaits.gaits.size()) +
                      " gaits: expected " + std::to_string(kGaitCount) + " (the action space)");
}

void SnakeTask::setTerrainRandomisation(const TerrainRandomisation& randomisation)
{
  checkTerrainRandomisation(randomisation, base_terrain_, "terrain_randomisation");
  randomisation_ = randomisation;
  if (!randomisation_.enabled())
    simulator_.world().setTerrain(base_terrain_);
}

void SnakeTask::setObstacleLayout(const std::optional<ObstacleLayout>& layout)
{
  if (layout)
  {
    checkLayout(*layout, config_.arena(), simulator_.world().snakeConfig().bodyLength(), config_.reachabilityGrid());
  }
  layout_ = layout;
  if (!layout_)
    simulator_.world().setObstacles({});
}

void SnakeTask::setNavigation(const NavigationConfig& navigation)
{
  if (!navigation.enabled)
  {
    navigator_.reset();
    return;
  }
  // The rays start at the nose, half a link ahead of the head's centre (SnakeWorld::rangeScan).
  navigator_ = std::make_unique<Navigator>(navigation, config_.range_sensor,
                                           simulator_.world().snakeConfig().body.rangeSensorOffset());
}

void SnakeTask::setCamera(const CameraConfig& camera)
{
  camera.validate();
  if (!camera.enabled)
  {
    camera_.reset();
    simulator_.world().clearPlant();
    return;
  }
  camera_ = camera;
}

void SnakeTask::setGoalDetector(std::shared_ptr<const GoalDetector> detector)
{
  detector_ = std::move(detector);
}

const GoalDetector& SnakeTask::goalDetector() const
{
  if (!detector_)
  {
    if (config_.camera_sensing.detector == GoalDetectorKind::LEARNED)
      throw ConfigError("task: camera_sensing: key 'detector': value 'learned' needs the learned detector, which "
                        "only a program linked with the agent layer installs (installGoalDetector: snake_train, "
                        "snake_evaluate, the training and evaluation nodes): expected colour here");
    detector_ = std::make_shared<ColourGoalDetector>();
  }
  return *detector_;
}

std::optional<double> SnakeTask::detectedBearing()
{
  detection_ = goalDetector().detect(frame_, *camera_);
  return detection_channel_.push(detection_);
}

void SnakeTask::takeFrame()
{
  if (!camera_)
    return;
  simulator_.world().renderCamera(*camera_, frame_);
  if (frame_observer_)
    frame_observer_(frame_);
}

Observation SnakeTask::reset(std::uint64_t seed)
{
  checkGoalSensing(config_, camera_.has_value(), navigator_ != nullptr);
  if (randomisation_.enabled())
    simulator_.world().setTerrain(drawTerrain(randomisation_, base_terrain_, seed));
  std::mt19937_64 rng(seed);
  const double half_x = config_.arena_length / 2.0 - config_.start_margin;
  const double half_y = config_.arena_width / 2.0 - config_.start_margin;
  const FixedMap* map = layout_ ? layout_->map() : nullptr;
  // Inside walls the whole body must start inside the arena (else it starts stuck in a wall): such a start is
  // redrawn. Without walls the first draw is taken, as in the paper's task.
  const bool walled = layout_ && config_.arena_walls && !map;
  const double body = simulator_.world().snakeConfig().bodyLength();
  double x = 0.0, y = 0.0, yaw = 0.0;
  for (int attempt = 0;; ++attempt)
  {
    x = uniformReal(rng, -half_x, half_x);
    y = uniformReal(rng, -half_y, half_y);
    yaw = uniformReal(rng, -M_PI, M_PI);
    const double tail_x = x - body * std::cos(yaw), tail_y = y - body * std::sin(yaw);
    if (!walled || (std::abs(tail_x) <= config_.arena_length / 2.0 - kWallClearance &&
                    std::abs(tail_y) <= config_.arena_width / 2.0 - kWallClearance))
      break;
    if (attempt > 1000)
      throw std::runtime_error("SnakeTask::reset: no start with the whole body inside the arena");
  }
  std::mt19937_64 jitter(streamSeed(seed, kMapJitterStream));
  auto jittered = [&](double value, double by) { return value + uniformReal(jitter, -by, by); };
  if (map)
  {
    // A map's own start and goal, moved a little in every episode.
    x = jittered(map->start.x, config_.map_start_jitter);
    y = jittered(map->start.y, config_.map_start_jitter);
    yaw = jittered(map->start.yaw, config_.map_heading_jitter * M_PI / 180.0);
  }
  simulator_.reset(x, y, yaw);
  const double hx = simulator_.world().headX();
  const double hy = simulator_.world().headY();
  if (map)
  {
    goal_x_ = jittered(map->goal.x, config_.map_start_jitter);
    goal_y_ = jittered(map->goal.y, config_.map_start_jitter);
  }
  else
  {
    // The goal (the paper's plant): uniform in the arena, at least min_goal_distance from the head.
    constexpr int kMaxTries = 100000;
    for (int attempt = 0;; ++attempt)
    {
      goal_x_ = uniformReal(rng, -half_x, half_x);
      goal_y_ = uniformReal(rng, -half_y, half_y);
      if (std::hypot(goal_x_ - hx, goal_y_ - hy) >= config_.min_goal_distance)
        break;
      if (attempt > kMaxTries)
        throw std::runtime_error("SnakeTask::reset: no goal at least min_goal_distance from the start");
    }
  }
  if (layout_)
  {
    std::vector<Obstacle> obstacles =
        drawLayout(*layout_, config_.arena(), StartPose{ x, y, yaw }, PlanePoint{ goal_x_, goal_y_ },
                   simulator_.world().snakeConfig().bodyLength(), seed, config_.reachabilityGrid());
    if (config_.arena_walls)
      for (const Obstacle& wall : arenaWalls(config_.arena()))
        obstacles.push_back(wall);
    simulator_.world().setObstacles(obstacles);
  }
  if (camera_)
    simulator_.world().setPlant(camera_->plant, goal_x_, goal_y_);
  readRangeSensor();
  takeFrame();
  if (navigator_)
    navigator_->reset(headPose(), ranges_, PlanePoint{ goal_x_, goal_y_ });
  const GoalSighting steering = steeringSighting();
  reward_beta_deg_ = steering.beta_deg;
  if (config_.goal_sensing == GoalSensing::CAMERA)
  {
    detection_channel_.reset(seed);
    observations_.resetDetected(detectedBearing(), usesRangeSensor() ? &ranges_ : nullptr);
  }
  else
    observations_.reset(steering, usesRangeSensor() ? &ranges_ : nullptr);
  return observe();
}

std::shared_ptr<const ObservationEncoder> SnakeTask::encoder() const
{
  return observationEncoder(config_);
}

std::shared_ptr<const ObservationEncoder> observationEncoder(const TaskConfig& task)
{
  return observationEncoder(task.observation, task.goal_sensing);
}

StepResult SnakeTask::step(int action)
{
  if (action < 0 || action >= kGaitCount)
    throw std::out_of_range("SnakeTask::step: action " + std::to_string(action) + " outside 0.." +
                            std::to_string(kGaitCount - 1));
  StepResult result;
  bool touched = false;
  const bool ok =
      simulator_.world().obstacles().empty()
          ? simulator_.executeAction(static_cast<Gait>(action), observer_)
          : simulator_.executeAction(static_cast<Gait>(action), [this, &touched](const SnakeWorld& world) {
              touched = touched || world.obstacleContactLinks() > 0;
              if (observer_)
                observer_(world);
            });
  result.collided = touched;
  const GoalSighting goal = goalSighting();
  if (!ok || !goal.finite())
  {
    // The state is meaningless after a blow-up: report the last valid state; the trainer ends the episode
    // and does not store this transition.
    result.failed = true;
    result.next_observation = observe();
    result.reward =
        stepReward(reward_beta_deg_, config_.beta_penalty_scale) - (touched ? config_.collision_penalty : 0.0);
    return result;
  }
  readRangeSensor();
  takeFrame();
  if (navigator_)
    navigator_->update(headPose(), ranges_);
  const GoalSighting steering = navigator_ ? steeringSighting() : goal;
  reward_beta_deg_ = steering.beta_deg;
  if (config_.goal_sensing == GoalSensing::CAMERA)
    observations_.updateDetected(action, detectedBearing(), usesRangeSensor() ? &ranges_ : nullptr);
  else
    observations_.update(action, steering, usesRangeSensor() ? &ranges_ : nullptr);
  result.next_observation = observe();
  if (goal.distance <= config_.goal_radius)
  {
    result.terminated = true;
    result.reward = config_.goal_reward;
  }
  else
  {
    result.reward = stepReward(steering.beta_deg, config_.beta_penalty_scale);
    if (touched && config_.terminate_on_contact)
    {
      result.terminated = true;
      result.ended_by_contact = true;
    }
  }
  if (touched)
    result.reward -= config_.collision_penalty;
  return result;
}

Observation SnakeTask::observe() const
{
  return observations_.observe();
}

bool SnakeTask::usesRangeSensor() const
{
  return config_.observation == TaskObservation::OBSTACLES || !simulator_.world().obstacles().empty() ||
         navigator_ != nullptr;
}

void SnakeTask::readRangeSensor()
{
  if (!usesRangeSensor())
    return;
  ranges_ = simulator_.world().rangeScan(config_.range_sensor);
}

EnvironmentInfo SnakeTask::info() const
{
  EnvironmentInfo info;
  info.sim_time = simTime();
  info.beta_deg = beta();
  info.goal_distance = distanceToGoal();
  info.terrain = simulator_.world().terrainConfig();
  if (usesRangeSensor())
    info.ranges = RangeReading{ config_.range_sensor, ranges_ };
  if (navigator_)
  {
    info.local_goal = navigator_->localGoal();
    info.navigation = navigator_->counts();
  }
  if (config_.goal_sensing == GoalSensing::CAMERA)
  {
    SensedGoal sensed;
    sensed.actions_since_seen = observations_.actionsSinceSeen();
    if (sensed.actions_since_seen >= 0)
      sensed.beta_deg = observations_.beta();
    info.sensed_goal = sensed;
  }
  return info;
}

std::string SnakeTask::sensingRecord() const
{
  if (config_.goal_sensing != GoalSensing::CAMERA)
    return sensingRecordOf(config_.goal_sensing);
  return sensingRecordOf(config_.goal_sensing, camera_ ? &*camera_ : nullptr, &goalDetector());
}

std::string sensingRecordOf(GoalSensing sensing, const CameraConfig* camera, const GoalDetector* detector)
{
  YAML::Node record;
  record["goal_sensing"] = goalSensingName(sensing);
  if (sensing == GoalSensing::CAMERA)
  {
    if (camera)
    {
      YAML::Node node = cameraConfigToYaml(*camera);
      node.remove("enabled");
      record["camera"] = node;
    }
    if (detector)
      record["detector"] = detector->describe();
  }
  YAML::Emitter out;
  out << record;
  return out.c_str();
}

HeadPose SnakeTask::headPose() const
{
  const SnakeWorld& w = simulator_.world();
  return HeadPose{ w.headX(), w.headY(), w.headYaw() };
}

GoalSighting SnakeTask::goalSighting() const
{
  return sightGoal(headPose(), PlanePoint{ goal_x_, goal_y_ });
}

GoalSighting SnakeTask::steeringSighting() const
{
  return snake_ddqn::steeringSighting(headPose(), PlanePoint{ goal_x_, goal_y_ }, navigator_.get());
}

double SnakeTask::beta() const
{
  return steeringSighting().beta_deg;
}

double SnakeTask::distanceToGoal() const
{
  return goalSighting().distance;
}

double SnakeTask::simTime() const
{
  return simulator_.world().time();
}

std::unique_ptr<SnakeTask> makeTask(const RunConfig& run)
{
  auto task = std::make_unique<SnakeTask>(run.task, run.snake, run.gaits, run.terrain);
  task->setObstacleLayout(run.obstacle_layout);
  task->setNavigation(run.navigation);
  task->setCamera(run.camera);
  return task;
}

std::unique_ptr<SnakeTask> makeTrainingTask(const RunConfig& run)
{
  std::unique_ptr<SnakeTask> task = makeTask(run);
  task->setTerrainRandomisation(run.terrain_randomisation);
  return task;
}

std::unique_ptr<SnakeTask> makeValidationTask(const RunConfig& run)
{
  if (run.training.model_selection != ModelSelection::VALIDATION)
    return nullptr;
  return makeTrainingTask(run);
}

}  // namespace snake_ddqn
