// The task with the goal seen, not told (task.goal_sensing camera): the observation's "not seen" and last-seen
// codes on hand-made detections, the detection channel's latency and drops, the config's rules, the simulator's
// sensing bit for bit today's, and the task on rendered frames: the plant in view gives the true beta's bin
// within one, a green box as the only green object leads the observation to the box.
#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "config_test_util.h"
#include "snake_ddqn/rl/obstacles/obstacle_observation.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/rl/robot/robot_controller.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/detection_channel.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/colours.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
namespace
{
using test::errorOf;
using test::expectContains;

const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

RunConfig runWith(const std::string& overrides, const std::vector<std::string>& files = {})
{
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.terrain = "mud";
  for (const std::string& file : files)
    sources.override_files.push_back(kConfigDir + "/" + file);
  sources.overrides = YAML::Load(overrides);
  sources.overrides_source = "test";
  return loadRunConfig(sources);
}

GoalDetection seenAt(double bearing_rad)
{
  GoalDetection d;
  d.visible = true;
  d.bearing = bearing_rad;
  d.range = 1.0;
  return d;
}

Observation codes(int bin, int age)
{
  return Observation({ bin, bin, bin, age, age, age });
}

// The encoding of ObservationBuilder's worked example, and the ends of the age scale.
TEST(CameraObservation, NotSeenAndLastSeenOnHandMadeDetections)
{
  ObservationBuilder builder(TaskObservation::PAPER, RangeSensorConfig{}, GoalSensing::CAMERA);
  builder.resetDetected(std::nullopt);
  EXPECT_EQ(builder.observe(), codes(60, 120)) << "never seen: bin 60, age code 120";
  EXPECT_EQ(builder.actionsSinceSeen(), -1);
  builder.updateDetected(1, std::nullopt);
  EXPECT_EQ(builder.observe(), codes(60, 120)) << "still never seen";
  builder.updateDetected(1, -6.5);  // floor(-6.5 / 3 + 60) = 57
  EXPECT_EQ(builder.observe(), codes(57, 0));
  builder.updateDetected(0, std::nullopt);
  EXPECT_EQ(builder.observe(), codes(57, 4));
  builder.updateDetected(2, std::nullopt);
  EXPECT_EQ(builder.observe(), codes(57, 8));
  EXPECT_DOUBLE_EQ(builder.beta(), -6.5) << "the last bearing seen";
  for (int k = 3; k <= 29; ++k)
    builder.updateDetected(1, std::nullopt);
  EXPECT_EQ(builder.observe(), codes(57, 116)) << "29 actions: 4 x 29 = 116";
  builder.updateDetected(1, std::nullopt);
  EXPECT_EQ(builder.observe(), codes(57, 116)) << "older ones stay at 116, below never seen";
  builder.updateDetected(1, 190.0);  // wrapped to -170 deg: floor(-170 / 3 + 60) = 3
  EXPECT_EQ(builder.observe(), codes(3, 0));
  builder.resetDetected(30.0);  // a new episode seeing the goal at once: bin 70
  EXPECT_EQ(builder.observe(), codes(70, 0));
  builder.resetDetected(std::nullopt);
  EXPECT_EQ(builder.observe(), codes(60, 120)) << "reset forgets the last episode's bearing";

  EXPECT_THROW(builder.updateDetected(1, std::nan("")), std::invalid_argument);
  EXPECT_EQ(builder.observe(), codes(60, 120)) << "the last observation kept";
  EXPECT_THROW(builder.reset(GoalSighting{ 0.0, 1.0 }), std::invalid_argument) << "the simulator's input refused";
  ObservationBuilder simulator(TaskObservation::PAPER, RangeSensorConfig{});
  EXPECT_THROW(simulator.resetDetected(0.0), std::invalid_argument);
  EXPECT_THROW(ObservationBuilder(TaskObservation::HISTORY, RangeSensorConfig{}, GoalSensing::CAMERA),
               std::invalid_argument);

  const auto encoder = builder.encoder();
  EXPECT_EQ(encoder->name(), "paper_camera") << "a paper policy is not loaded for camera sensing";
  EXPECT_EQ(encoder->codeCount(), 6);
  EXPECT_EQ(encoder->rows(), 6);
  EXPECT_EQ(encoder->columns(), 121);
  EXPECT_EQ(encoder->rowReplicatedCodes(), 0);
  const std::vector<float> input = encoder->input(codes(57, 4));
  EXPECT_EQ(input[2 * 121 + 57], 1.0f);   // row 2: V^57
  EXPECT_EQ(input[3 * 121 + 4], 1.0f);    // row 3: V^4
  EXPECT_EQ(input[3 * 121 + 6], 0.5f);
  EXPECT_EQ(input[3 * 121 + 57], 0.0f);
}

// Camera sensing among obstacles: the last bearing seen and its age beside the range sensor's nearness, in
// the 8 x 121 input (ObstacleCameraEncoder). The scan is obstacle_observation.h's worked example: a post 0.5 m
// straight ahead now (nearness round(20 (1 - 0.5 / 2)) = 15 at bin 60), 0.7 m one action before (13).
TEST(CameraObservation, AmongObstaclesTheAgeAndTheScanInEightRows)
{
  const RangeSensorConfig sensor;  // 121 rays all around, 2 m
  const double none = std::numeric_limits<double>::infinity();
  std::vector<double> before(121, none), now(121, none);
  before[60] = 0.7;
  now[60] = 0.5;
  ObservationBuilder builder(TaskObservation::OBSTACLES, sensor, GoalSensing::CAMERA);
  builder.resetDetected(-6.5, &before);  // seen at once: bin 57, age 0
  Observation o = builder.observe();
  ASSERT_EQ(o.size(), 244) << "bearing bin, age code, 121 nearness codes now, 121 before";
  EXPECT_EQ(o[0], 57);
  EXPECT_EQ(o[1], kSeenNowCode);
  EXPECT_EQ(o[2 + 60], 13);
  EXPECT_EQ(o[2 + 121 + 60], 13) << "after a reset the step before is the reset's scan";
  builder.updateDetected(1, std::nullopt, &now);  // not seen now: last seen one action ago
  o = builder.observe();
  EXPECT_EQ(o[0], 57);
  EXPECT_EQ(o[1], 4);
  EXPECT_EQ(o[2 + 60], 15);
  EXPECT_EQ(o[2 + 121 + 60], 13);
  builder.resetDetected(std::nullopt, &now);
  EXPECT_EQ(builder.observe()[0], 60) << "never seen: straight ahead";
  EXPECT_EQ(builder.observe()[1], kNeverSeenCode);

  const auto encoder = builder.encoder();
  EXPECT_EQ(encoder->name(), "obstacles_camera") << "neither an obstacles nor a paper_camera policy loads for it";
  EXPECT_EQ(encoder->codeCount(), 244);
  EXPECT_EQ(encoder->rows(), 8);
  EXPECT_EQ(encoder->columns(), 121);
  EXPECT_EQ(encoder->rowReplicatedCodes(), 0);
  ASSERT_TRUE(encoder->valid(o));
  const std::vector<float> input = encoder->input(o);
  ASSERT_EQ(input.size(), 8u * 121u);
  for (int r : { 0, 1, 2, 4 })
  {
    EXPECT_EQ(input[r * 121 + 57], 1.0f) << "row " << r << ": V^57";
    EXPECT_EQ(input[r * 121 + 59], 0.5f) << "row " << r;
    EXPECT_EQ(input[r * 121 + 60], 0.0f) << "row " << r << ": no nearness in a bearing row";
  }
  EXPECT_EQ(input[3 * 121 + 4], 1.0f) << "row 3: V^4, the age";
  EXPECT_EQ(input[3 * 121 + 6], 0.5f);
  EXPECT_EQ(input[3 * 121 + 57], 0.0f);
  EXPECT_FLOAT_EQ(input[5 * 121 + 60], 0.75f) << "rows 5-6: nearness now / 20";
  EXPECT_FLOAT_EQ(input[6 * 121 + 60], 0.75f);
  EXPECT_FLOAT_EQ(input[7 * 121 + 60], 0.65f) << "row 7: the step before's";
  EXPECT_EQ(input[5 * 121 + 57], 0.0f);
}

TEST(DetectionChannel, LatencyDeliversTheDetectionOfKActionsAgo)
{
  CameraSensingConfig config;
  config.latency = 2;
  DetectionChannel channel(config);
  channel.reset(7);
  EXPECT_EQ(channel.push(seenAt(0.1)), std::nullopt) << "no frame two actions old yet";
  EXPECT_EQ(channel.push(seenAt(0.2)), std::nullopt);
  GoalDetection unseen;
  unseen.bearing = 0.4;  // meaningless when not visible
  const std::optional<double> third = channel.push(unseen);
  ASSERT_TRUE(third.has_value());
  EXPECT_DOUBLE_EQ(*third, 0.1 * 180.0 / M_PI) << "the first frame's, in degrees";
  EXPECT_DOUBLE_EQ(*channel.push(seenAt(-0.3)), 0.2 * 180.0 / M_PI);
  EXPECT_EQ(channel.push(seenAt(0.5)), std::nullopt) << "the third frame did not see the goal";
  EXPECT_DOUBLE_EQ(*channel.push(seenAt(0.6)), -0.3 * 180.0 / M_PI);
  channel.reset(7);
  EXPECT_EQ(channel.push(seenAt(0.1)), std::nullopt) << "reset forgets the detections in flight";

  DetectionChannel now(CameraSensingConfig{});
  now.reset(1);
  EXPECT_DOUBLE_EQ(*now.push(seenAt(-0.25)), -0.25 * 180.0 / M_PI) << "latency 0: this frame's";
  GoalDetection no_bearing = seenAt(std::nan(""));
  EXPECT_EQ(now.push(no_bearing), std::nullopt);
}

TEST(DetectionChannel, DropProbabilityOneNeverSeesZeroNeverDrops)
{
  CameraSensingConfig config;
  config.drop_probability = 1.0;
  DetectionChannel always(config);
  config.drop_probability = 0.0;
  DetectionChannel never(config);
  config.drop_probability = 0.25;
  DetectionChannel some(config);
  DetectionChannel same(config);
  int kept = 0;
  std::vector<bool> first_pass;
  for (std::uint64_t seed : { 1u, 2u })
  {
    always.reset(seed);
    never.reset(seed);
    some.reset(seed);
    for (int i = 0; i < 1000; ++i)
    {
      EXPECT_EQ(always.push(seenAt(0.1)), std::nullopt);
      EXPECT_TRUE(never.push(seenAt(0.1)).has_value());
      const bool delivered = some.push(seenAt(0.1)).has_value();
      kept += delivered;
      if (seed == 1)
        first_pass.push_back(delivered);
    }
  }
  // 2000 draws of p = 0.75: the standard deviation of the kept count is sqrt(2000 * 0.75 * 0.25) = 19.
  EXPECT_NEAR(kept, 1500, 100);
  same.reset(1);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(same.push(seenAt(0.1)).has_value(), first_pass[static_cast<std::size_t>(i)])
        << "the episode seed repeats the drops, at " << i;
}

TEST(CameraSensingConfig, DefaultsAndErrorsNameKeyValueAndExpectation)
{
  const TaskConfig shipped = loadTaskConfig(kConfigDir + "/task.yaml");
  EXPECT_EQ(shipped.goal_sensing, GoalSensing::SIMULATOR);
  EXPECT_EQ(shipped.camera_sensing.latency, 0);
  EXPECT_EQ(shipped.camera_sensing.drop_probability, 0.0);
  auto taskError = [](const std::string& yaml) {
    return errorOf([&] { taskConfigFromYaml(YAML::Load(yaml), "task.yaml"); });
  };
  std::string e = taskError("{goal_sensing: sonar}");
  expectContains(e, "'goal_sensing'");
  expectContains(e, "'sonar'");
  expectContains(e, "simulator");
  expectContains(e, "camera");
  e = taskError("{camera_sensing: {latency: -1}}");
  expectContains(e, "'latency'");
  expectContains(e, "'-1'");
  e = taskError("{camera_sensing: {drop_probability: 1.5}}");
  expectContains(e, "'drop_probability'");
  expectContains(e, "'1.5'");
  e = taskError("{camera_sensing: {latncy: 1}}");
  expectContains(e, "latency");
  e = taskError("{goal_sensing: camera, observation: history}");
  expectContains(e, "'goal_sensing'");
  expectContains(e, "observation paper");
  EXPECT_EQ(taskError("{goal_sensing: camera, camera_sensing: {latency: 2, drop_probability: 0.1}}"), "");
  const TaskConfig read =
      taskConfigFromYaml(YAML::Load("{goal_sensing: camera, camera_sensing: {latency: 2, drop_probability: 0.1}}"),
                         "task.yaml");
  const TaskConfig back = taskConfigFromYaml(taskConfigToYaml(read), "round trip");
  EXPECT_EQ(back.goal_sensing, GoalSensing::CAMERA);
  EXPECT_EQ(back.camera_sensing.latency, 2);
  EXPECT_EQ(back.camera_sensing.drop_probability, 0.1);

  // Between sections (loadRunConfig, and SnakeTask::reset for a task built by hand).
  e = errorOf([] { runWith("{task: {goal_sensing: camera}}"); });
  expectContains(e, "'goal_sensing'");
  expectContains(e, "camera.enabled");
  e = errorOf([] { runWith("{}", { "camera_sensing.yaml", "planner.yaml" }); });
  expectContains(e, "'goal_sensing'");
  expectContains(e, "navigation.enabled");
  const RunConfig run = runWith("{}", { "camera_sensing.yaml" });
  EXPECT_EQ(run.task.goal_sensing, GoalSensing::CAMERA);
  EXPECT_TRUE(run.camera.enabled);
  SnakeTask by_hand(run.task, run.snake, run.gaits, run.terrain);
  e = errorOf([&] { by_hand.reset(1); });
  expectContains(e, "camera.enabled");
  e = errorOf([&] { validateRobotControllerConfig(RobotControllerConfig{}, run.task); });
  expectContains(e, "'goal_sensing'");
}

struct Trace
{
  std::vector<Observation> observations;
  std::vector<double> rewards;
  std::vector<double> heads;
};

Trace traceOf(SnakeTask& task, std::uint64_t seed, int steps)
{
  Trace t;
  t.observations.push_back(task.reset(seed));
  for (int step = 0; step < steps; ++step)
  {
    const StepResult r = task.step(step % 3);
    t.observations.push_back(r.next_observation);
    t.rewards.push_back(r.reward);
    const HeadPose h = task.headPose();
    t.heads.insert(t.heads.end(), { h.x, h.y, h.yaw });
    if (r.terminated || r.failed)
      break;
  }
  return t;
}

void expectSameBytes(const Trace& a, const Trace& b)
{
  EXPECT_EQ(a.observations, b.observations);
  ASSERT_EQ(a.rewards.size(), b.rewards.size());
  EXPECT_EQ(std::memcmp(a.rewards.data(), b.rewards.data(), a.rewards.size() * sizeof(double)), 0);
  ASSERT_EQ(a.heads.size(), b.heads.size());
  EXPECT_EQ(std::memcmp(a.heads.data(), b.heads.data(), a.heads.size() * sizeof(double)), 0);
}

// The option absent, written as simulator, with camera_sensing settings that simulator sensing ignores, and with
// the camera on: the same episode byte for byte, in one process.
TEST(CameraSensingTask, SimulatorSensingIsTodaysTaskBitForBit)
{
  constexpr int kSteps = 12;
  const std::unique_ptr<SnakeTask> absent = makeTask(runWith("{}"));
  const std::unique_ptr<SnakeTask> simulator = makeTask(runWith("{task: {goal_sensing: simulator}}"));
  const std::unique_ptr<SnakeTask> ignored = makeTask(
      runWith("{task: {goal_sensing: simulator, camera_sensing: {latency: 3, drop_probability: 0.5}}}"));
  const std::unique_ptr<SnakeTask> camera_on =
      makeTask(runWith("{task: {goal_sensing: simulator}, camera: {enabled: true}}"));
  EXPECT_EQ(absent->encoder()->name(), "paper");
  EXPECT_EQ(camera_on->encoder()->name(), "paper");
  const Trace today = traceOf(*absent, 5, kSteps);
  EXPECT_EQ(today.rewards.size(), static_cast<std::size_t>(kSteps));
  expectSameBytes(today, traceOf(*simulator, 5, kSteps));
  expectSameBytes(today, traceOf(*ignored, 5, kSteps));
  expectSameBytes(today, traceOf(*camera_on, 5, kSteps));
}

// The plant in view, the latest frame's detection, no drops: the observation's bin is the true beta's within
// one. Why one bin (3 deg) is enough: the camera sits 0.05 m ahead of the head link's centre, from which beta is
// taken, so with the goal at least 1 m away (closer ends the episode) and within the +-50 deg field of view the
// two bearings differ by at most asin(0.05 sin 50 deg / 1 m) = 2.2 deg; the detector's bearing error on
// rendered frames is below 0.5 deg (test_goal_detector); and beta near a bin's edge may fall either side.
TEST(CameraSensingTask, ThePlantInViewGivesTheTrueBetasBinWithinOne)
{
  const RunConfig run = runWith("{}", { "camera_sensing.yaml" });
  const std::unique_ptr<SnakeTask> task = makeTask(run);
  EXPECT_EQ(task->encoder()->name(), "paper_camera");
  const std::unique_ptr<SnakeTask> truth = makeTask(runWith("{}"));
  int seen = 0, unseen = 0;
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
  {
    Observation o = task->reset(seed);
    truth->reset(seed);
    for (int step = 0;; ++step)
    {
      const double beta = task->beta();  // the simulator's, also the reward's
      const int true_bin = betaToBin(beta);
      if (task->lastDetection().visible)
      {
        ++seen;
        EXPECT_EQ(o[3], kSeenNowCode) << seed << " " << step;
        EXPECT_LE(std::abs(o[0] - true_bin), 1) << "seed " << seed << " step " << step << " beta " << beta;
        worst = std::max(worst, std::abs(task->lastDetection().bearing * 180.0 / M_PI - beta));
      }
      else
      {
        ++unseen;
        EXPECT_NE(o[3], kSeenNowCode);
        EXPECT_TRUE(std::abs(beta) > 40.0 || task->distanceToGoal() > 3.5)
            << "a goal well inside the view and range is seen; seed " << seed << " beta " << beta;
      }
      if (step == 8)
        break;
      const StepResult r = task->step(1);
      const StepResult t = truth->step(1);
      EXPECT_EQ(r.reward, t.reward) << "the reward is the simulator's, bit for bit";
      o = r.next_observation;
      if (r.terminated || r.failed)
        break;
    }
  }
  std::cout << "[measured] " << seen << " frames with the plant detected (worst bearing - beta "
            << worst << " deg), " << unseen << " without\n";
  EXPECT_GT(seen, 5);
  EXPECT_GT(unseen, 0) << "random start headings leave the goal out of view in some episodes";
  // What detection adds to a step (the library's build, not this -O0 test's): CPU time of the detector a frame.
  const ColourGoalDetector detector;
  constexpr int kFrames = 50;
  const bool last_visible = task->lastDetection().visible;
  const std::clock_t start = std::clock();
  for (int i = 0; i < kFrames; ++i)
    EXPECT_EQ(detector.detect(*task->cameraFrame(), *task->camera()).visible, last_visible);
  std::cout << "[measured] the colour detector: "
            << 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kFrames
            << " ms of CPU a 160 x 120 frame\n";
}

// What a policy trained on the task records of its sensing: nothing of a camera for the simulator's beta; the
// camera's size, field of view, mount and plant and the detector's kind and thresholds for camera sensing.
TEST(CameraSensingTask, TheSensingRecordNamesTheCameraAndTheDetector)
{
  EXPECT_EQ(makeTask(runWith("{}"))->sensingRecord(), "goal_sensing: simulator");
  EXPECT_EQ(makeTask(runWith("{camera: {enabled: true}}"))->sensingRecord(), "goal_sensing: simulator")
      << "frames taken but not steered by";
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{}", { "camera_sensing.yaml" }));
  const YAML::Node record = YAML::Load(task->sensingRecord());
  EXPECT_EQ(record["goal_sensing"].as<std::string>(), "camera");
  EXPECT_EQ(record["camera"]["width"].as<int>(), 160);
  EXPECT_EQ(record["camera"]["horizontal_fov"].as<double>(), 100.0);
  EXPECT_EQ(record["camera"]["mount"]["x"].as<double>(), 0.05);
  EXPECT_EQ(record["camera"]["plant"]["height"].as<double>(), 0.3);
  EXPECT_FALSE(record["camera"]["enabled"].IsDefined());
  EXPECT_EQ(record["detector"]["kind"].as<std::string>(), "colour");
  EXPECT_EQ(record["detector"]["min_green"].as<int>(), 80);
  EXPECT_EQ(makeTask(runWith("{task: {camera_sensing: {latency: 2, drop_probability: 0.5}}}", { "camera_sensing.yaml" }))
                ->sensingRecord(),
            task->sensingRecord())
      << "latency and drops are conditions of an evaluation, not recorded";
  EXPECT_NE(makeTask(runWith("{camera: {horizontal_fov: 90}}", { "camera_sensing.yaml" }))->sensingRecord(),
            task->sensingRecord());
  EXPECT_EQ(sensingRecordOf(GoalSensing::SIMULATOR), "goal_sensing: simulator");
}

// The obstacle task with camera sensing: the same actions give the same physics as with the simulator's beta,
// so the scan's codes equal the simulator-sensing task's code for code; only the goal's codes are the camera's.
TEST(CameraSensingTask, AmongObstaclesTheScanIsTheSimulatorSensingTasks)
{
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{}", { "tasks/obstacles.yaml", "camera_sensing.yaml" }));
  const std::unique_ptr<SnakeTask> truth = makeTask(runWith("{}", { "tasks/obstacles.yaml" }));
  EXPECT_EQ(task->encoder()->name(), "obstacles_camera");
  EXPECT_EQ(truth->encoder()->name(), "obstacles");
  int seen = 0, near_codes = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    Observation o = task->reset(seed);
    Observation t = truth->reset(seed);
    for (int step = 0;; ++step)
    {
      ASSERT_EQ(o.size(), t.size() + 1);
      for (int c = 1; c < t.size(); ++c)
      {
        ASSERT_EQ(o[c + 1], t[c]) << "seed " << seed << " step " << step << " code " << c;
        near_codes += t[c] > 0 ? 1 : 0;
      }
      if (task->lastDetection().visible)
      {
        ++seen;
        EXPECT_EQ(o[1], kSeenNowCode);
        EXPECT_LE(std::abs(o[0] - t[0]), 1) << "seed " << seed << " step " << step;
      }
      if (step == 8)
        break;
      const StepResult r = task->step(step % 3);
      const StepResult s = truth->step(step % 3);
      EXPECT_EQ(r.reward, s.reward) << "the reward is the simulator's, bit for bit";
      o = r.next_observation;
      t = s.next_observation;
      if (r.terminated || r.failed)
        break;
    }
  }
  std::cout << "[measured] among obstacles: " << seen << " frames with the plant detected, " << near_codes
            << " nearness codes above 0\n";
  EXPECT_GT(near_codes, 0) << "the arena's walls and obstacles are in the scans";
}

EnvironmentInfo sensedInfo(double true_beta_deg, std::optional<double> sensed_beta_deg, int actions_since_seen)
{
  EnvironmentInfo info;
  info.beta_deg = true_beta_deg;
  info.goal_distance = 2.0;
  info.sensed_goal = SensedGoal{ sensed_beta_deg, actions_since_seen };
  return info;
}

// The baselines on camera sensing's footing steer by the goal as the observation has it, never the
// simulator's beta; the search rule turns the way it was last seen, else left.
TEST(SensedGoalPolicy, SteersByTheLastBearingSeenElseSearchesLeft)
{
  const int left = static_cast<int>(Gait::LEFT_SERPENTINE), right = static_cast<int>(Gait::RIGHT_SERPENTINE),
            straight = static_cast<int>(Gait::RECTILINEAR);
  const std::unique_ptr<Policy> heuristic = makeBaselinePolicy("heuristic", 3, 15.0, GoalSensing::CAMERA);
  EXPECT_EQ(heuristic->name(), "heuristic");
  const Observation any(60);
  EXPECT_EQ(heuristic->selectAction(any, sensedInfo(-40.0, 30.0, 0)), left) << "seen now at +30 deg";
  EXPECT_EQ(heuristic->selectAction(any, sensedInfo(40.0, -20.0, 3)), right) << "last seen at -20 deg";
  EXPECT_EQ(heuristic->selectAction(any, sensedInfo(-40.0, 5.0, 2)), straight) << "last seen ahead";
  EXPECT_EQ(heuristic->selectAction(any, sensedInfo(-40.0, std::nullopt, -1)), left) << "never seen: search left";
  EXPECT_THROW(heuristic->selectAction(any, EnvironmentInfo{}), std::logic_error) << "no camera sensing";
  EXPECT_EQ(makeBaselinePolicy("heuristic", 3, 15.0)->selectAction(any, sensedInfo(-40.0, 30.0, 0)), right)
      << "simulator sensing: the simulator's beta, as today";
  EXPECT_NE(dynamic_cast<RandomPolicy*>(makeBaselinePolicy("random", 3, 15.0, GoalSensing::CAMERA).get()), nullptr);

  // The avoider: a wall 0.3 m away on every bearing from -60 to +60 deg (sensor of 121 rays all around, 3 deg
  // apart; ray 60 ahead). The goal last seen straight ahead: the nearest free bearing is +-63 deg (ties: the
  // lower, -63), so it turns right; never seen, the search's +90 deg is free: left.
  const std::unique_ptr<Policy> avoider = makeBaselinePolicy("avoider", 3, 15.0, GoalSensing::CAMERA);
  EXPECT_EQ(avoider->name(), "avoider");
  RangeReading reading;
  reading.ranges.assign(121, std::numeric_limits<double>::infinity());
  for (int ray = 40; ray <= 80; ++ray)
    reading.ranges[static_cast<std::size_t>(ray)] = 0.3;
  EnvironmentInfo info = sensedInfo(0.0, 0.0, 1);
  info.ranges = reading;
  EXPECT_EQ(avoider->selectAction(any, info), right);
  info.sensed_goal = SensedGoal{ std::nullopt, -1 };
  EXPECT_EQ(avoider->selectAction(any, info), left);
}

// An evaluation with camera sensing counts when the goal was in view, the counts agree with the task's own
// detections, and the sensing CSV is written beside the episodes'.
TEST(CameraSensingTask, TheEvaluationCountsWhenTheGoalWasSeen)
{
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{}", { "camera_sensing.yaml" }));
  const std::unique_ptr<Policy> heuristic = makeBaselinePolicy("heuristic", 3, 15.0, GoalSensing::CAMERA);
  EvaluationConfig config;
  config.episodes = 4;
  config.max_episode_steps = 12;
  Evaluator evaluator(*task, *heuristic, config);
  int decisions_seen = 0;
  FunctionPolicy watcher("watch", [&](const Observation& o, const EnvironmentInfo& info) {
    EXPECT_EQ(info.sensed_goal->actions_since_seen == 0, task->lastDetection().visible);
    decisions_seen += task->lastDetection().visible ? 1 : 0;
    return heuristic->selectAction(o, info);
  });
  Evaluator watched(*task, watcher, config);
  std::vector<EpisodeOutcome> outcomes = evaluator.run();
  const std::vector<EpisodeOutcome> again = watched.run();
  ASSERT_EQ(outcomes.size(), again.size());
  int counted = 0, started_unseen = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i)
  {
    ASSERT_TRUE(outcomes[i].sensing);
    EXPECT_EQ(outcomes[i].actions, again[i].actions) << "the same episode, the same decisions";
    EXPECT_EQ(outcomes[i].sensing->actions_seen, again[i].sensing->actions_seen);
    EXPECT_LE(outcomes[i].sensing->actions_seen, outcomes[i].steps);
    EXPECT_EQ(outcomes[i].sensing->seen_at_start, outcomes[i].sensing->first_seen_action == 0);
    counted += outcomes[i].sensing->actions_seen;
    started_unseen += outcomes[i].sensing->seen_at_start ? 0 : 1;
  }
  EXPECT_EQ(counted, decisions_seen);
  std::cout << "[measured] " << counted << " decisions with the goal seen, " << started_unseen << " of "
            << outcomes.size() << " episodes started with it out of view\n";

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("snake_ddqn_test_camera_sensing_" + std::to_string(::getpid()));
  writeEvaluationCsv(dir.string(), "mud", "mud", "heuristic", outcomes, summarize(outcomes));
  std::ifstream in(dir / "mud_sensing.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "terrain,policy,episode,seed,seen_at_start,first_seen_action,actions_seen");
  std::getline(in, line);
  EXPECT_EQ(line, sensingCsvRow("mud", "heuristic", outcomes[0]));
  std::filesystem::remove_all(dir);
  outcomes[0].sensing.reset();
  EXPECT_THROW(sensingCsvRow("mud", "heuristic", outcomes[0]), std::invalid_argument);
}

// Latency 2 and drops on the rendered task: the observation is the detection of two actions ago; with drop
// probability 1 the goal is never seen, whatever the frames show.
TEST(CameraSensingTask, LatencyAndDropsOnTheTask)
{
  const std::unique_ptr<SnakeTask> late =
      makeTask(runWith("{task: {camera_sensing: {latency: 2}}}", { "camera_sensing.yaml" }));
  const std::unique_ptr<SnakeTask> dropped =
      makeTask(runWith("{task: {camera_sensing: {drop_probability: 1.0}}}", { "camera_sensing.yaml" }));
  std::vector<GoalDetection> detections;
  std::vector<Observation> observations;
  std::uint64_t seed = 1;  // the first episode that starts with the plant in view
  observations.push_back(late->reset(seed));
  while (!late->lastDetection().visible && seed < 20)
    observations.back() = late->reset(++seed);
  detections.push_back(late->lastDetection());
  Observation d = dropped->reset(seed);
  EXPECT_EQ(d, codes(60, kNeverSeenCode));
  int visible = 0;
  for (int step = 0; step < 8; ++step)
  {
    observations.push_back(late->step(step % 2 ? 1 : 2).next_observation);
    detections.push_back(late->lastDetection());
    EXPECT_EQ(dropped->step(step % 2 ? 1 : 2).next_observation, codes(60, kNeverSeenCode));
    EXPECT_TRUE(dropped->lastDetection().visible == late->lastDetection().visible) << "the same frames";
  }
  ASSERT_EQ(observations.size(), detections.size());
  for (std::size_t t = 0; t < observations.size(); ++t)
  {
    if (t < 2)
    {
      EXPECT_EQ(observations[t], codes(60, kNeverSeenCode)) << "no detection two actions old yet";
      continue;
    }
    const GoalDetection& used = detections[t - 2];
    if (used.visible)
    {
      ++visible;
      EXPECT_EQ(observations[t], codes(betaToBin(used.bearing * 180.0 / M_PI), kSeenNowCode)) << t;
    }
    else
      EXPECT_NE(observations[t][3], kSeenNowCode) << t;
  }
  EXPECT_GT(visible, 2) << "seed " << seed << " starts with the plant in view";
}

// The episode ends at the true goal whatever the camera sees: never seeing it (drop probability 1), the task ends
// at the same step as the simulator's, steered by the simulator's beta (a goal radius of 2.5 m, 2.6 m away at the
// start, to end within a few actions).
TEST(CameraSensingTask, TheEpisodeEndsAtTheTrueGoal)
{
  const std::string task = "{task: {goal_radius: 2.5, min_goal_distance: 2.6, camera_sensing: {drop_probability: 1.0}}}";
  const std::unique_ptr<SnakeTask> blind = makeTask(runWith(task, { "camera_sensing.yaml" }));
  const std::unique_ptr<SnakeTask> truth = makeTask(runWith("{task: {goal_radius: 2.5, min_goal_distance: 2.6}}"));
  blind->reset(2);
  truth->reset(2);
  bool ended = false;
  int steps = 0;
  for (; steps < 40 && !ended; ++steps)
  {
    const double beta = truth->beta();
    const int action = beta > 10.0 ? 1 : beta < -10.0 ? 2 : 0;
    const StepResult b = blind->step(action);
    const StepResult t = truth->step(action);
    ASSERT_FALSE(t.failed);
    EXPECT_EQ(b.next_observation[3], kNeverSeenCode);
    EXPECT_EQ(b.terminated, t.terminated) << steps;
    EXPECT_EQ(b.reward, t.reward) << steps;
    ended = t.terminated;
  }
  EXPECT_TRUE(ended) << "the head came within 2.5 m of the goal";
  EXPECT_GT(steps, 1) << "not at the first action: the steps before it were not terminal in either";
  EXPECT_LE(blind->distanceToGoal(), 2.5);
}

/// The classical detector on a frame whose obstacle 0 is painted the plant's green at its shade (the renderer
/// draws obstacles grey; this stands in for a green box in the scene). Reads labels only to paint: the
/// detection itself is ColourGoalDetector's on rgb and depth.
class GreenObstacleDetector : public GoalDetector
{
public:
  GoalDetection detect(const CameraFrame& frame, const CameraConfig& camera) const override
  {
    CameraFrame painted = frame;
    for (std::size_t i = 0; i < painted.labels.size(); ++i)
      if (painted.labels[i] == kLabelFirstObstacle)
      {
        const double shade = painted.rgb[3 * i] / (255.0 * kStaticObstacleColour.r);
        painted.rgb[3 * i] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.r * shade + 0.5));
        painted.rgb[3 * i + 1] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.g * shade + 0.5));
        painted.rgb[3 * i + 2] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.b * shade + 0.5));
      }
    return ColourGoalDetector().detect(painted, camera);
  }
  YAML::Node describe() const override
  {
    YAML::Node node;
    node["kind"] = "green_obstacle";  // a test's: the colour detector on frames whose first obstacle is painted
    return node;
  }
};

// A green box as the only green object in view (the plant removed): the observation points at the box, as a
// false detection would mislead a robot; the reward stays the simulator's towards the true goal.
TEST(CameraSensingTask, AGreenBoxAloneLeadsTheObservationToTheBox)
{
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{}", { "camera_sensing.yaml" }));
  const std::string colour_record = task->sensingRecord();
  task->setGoalDetector(std::make_shared<GreenObstacleDetector>());
  EXPECT_NE(task->sensingRecord(), colour_record) << "the record is the detector in use";
  EXPECT_EQ(YAML::Load(task->sensingRecord())["detector"]["kind"].as<std::string>(), "green_obstacle");
  task->reset(4);
  SnakeWorld& world = task->worldForExternalControl();
  world.clearPlant();
  const HeadPose head = task->headPose();
  // The box 1.2 m from the head, 25 deg to the side away from the goal.
  const double side = task->beta() > 0.0 ? -1.0 : 1.0;
  const double box_bearing = head.yaw + side * 25.0 * M_PI / 180.0;
  Obstacle box;
  box.length = box.width = box.height = 0.2;
  box.x = head.x + 1.2 * std::cos(box_bearing);
  box.y = head.y + 1.2 * std::sin(box_bearing);
  world.setObstacles({ box });
  const StepResult r = task->step(1);
  ASSERT_FALSE(r.failed);
  ASSERT_TRUE(task->lastDetection().visible);
  const HeadPose now = task->headPose();
  const double to_box = computeBeta(now.x, now.y, now.yaw, box.x, box.y);
  std::cout << "[measured] box at beta " << to_box << " deg, goal at " << task->beta() << " deg, observed bin "
            << r.next_observation[0] << "\n";
  EXPECT_LE(std::abs(r.next_observation[0] - betaToBin(to_box)), 1) << "the box is taken for the goal";
  EXPECT_EQ(r.next_observation[3], kSeenNowCode);
  EXPECT_GT(std::abs(r.next_observation[0] - betaToBin(task->beta())), 5) << "not the true goal's bin";
  EXPECT_DOUBLE_EQ(r.reward, stepReward(task->beta(), task->config().beta_penalty_scale));
}

}  // namespace
}  // namespace snake_ddqn
