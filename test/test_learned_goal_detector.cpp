// The learned goal detector (agent/perception) with its shipped weights (models/goal_detector.pt): it finds the
// plant at most places of a grid in frames the camera renders on a SnakeWorld with the default look, and a known
// share of them; rejects a frame with only a green box; bad weights files and frames give clear errors; inference
// is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/agent/torch_threads.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_world.h"

#include "camera_test_util.h"
#include "config_test_util.h"

namespace snake_ddqn
{
namespace
{
constexpr double kCameraX = 0.05;  // the default camera's x on a head at the origin heading +x [m]
constexpr double kDeg = M_PI / 180.0;
// Half a beta bin (the target for the rms bearing error): a single clean frame must do as well.
constexpr double kBearingTolerance = 1.5 * kDeg;

const std::string kShippedWeights = std::string(SNAKE_DDQN_SOURCE_DIR) + "/models/goal_detector.pt";

using test::cameraOn;
using test::worldAtOrigin;


class ShippedDetector : public ::testing::Test
{
protected:
  static void SetUpTestSuite() { configureTorchThreads(1, 1); }

  /// Renders the plant at `range` [m] and `bearing` [rad, left positive] from the camera and detects it.
  GoalDetection detectPlantAt(double range, double bearing)
  {
    auto world = worldAtOrigin();
    world->setPlant(PlantConfig(), kCameraX + range * std::cos(bearing), range * std::sin(bearing));
    CameraFrame frame;
    world->renderCamera(cameraOn(), frame);
    const GoalDetection d = detector_.detect(frame, cameraOn());
    std::cout << "[measured] plant at " << range << " m, " << bearing / kDeg << " deg: visible " << d.visible
              << ", bearing error " << (d.bearing - bearing) / kDeg << " deg, range error " << d.range - range
              << " m, confidence " << d.confidence << "\n";
    return d;
  }

  LearnedGoalDetector detector_ = LearnedGoalDetector::load(kShippedWeights);
};

TEST_F(ShippedDetector, LoadsForTheDefaultCamera)
{
  EXPECT_EQ(detector_.width(), cameraOn().width);
  EXPECT_EQ(detector_.height(), cameraOn().height);
  EXPECT_GT(detector_.threshold(), 0.0);
  EXPECT_LT(std::filesystem::file_size(kShippedWeights), 1u << 20);  // small enough to ship
}

// The plant on a grid of 63 places on today's default look (its ground and light lie in the training's ranges, the
// plant's green and the noise do not): 0.5-3.5 m from the camera, -30 to 30 deg in steps of 10. The shipped
// weights (36000 training frames) find 62 of the 63; the ones before them found 55 (18000 frames) and 54 (6000).
// At least 58 (a margin for another CPU's arithmetic near the threshold), each found one with its bearing within
// half a beta bin and its range (from the depth image) within 10% of the true ones.
TEST_F(ShippedDetector, FindsThePlantOnAGridOfPlaces)
{
  int places = 0, found = 0;
  for (const double range : { 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 3.5 })
    for (const double bearing_deg : { -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0 })
    {
      const double bearing = bearing_deg * kDeg;
      const GoalDetection d = detectPlantAt(range, bearing);
      ++places;
      if (!d.visible)
        continue;
      ++found;
      EXPECT_NEAR(d.bearing, bearing, kBearingTolerance) << range << " m, " << bearing_deg << " deg";
      EXPECT_NEAR(d.range, range, 0.1 * range) << range << " m, " << bearing_deg << " deg";
      EXPECT_GE(d.confidence, detector_.threshold());
    }
  ASSERT_EQ(places, 63);
  std::cout << "[measured] found " << found << " of " << places << " places\n";
  EXPECT_GE(found, 58);
}

// Deterministic: the same frame, the same detection, bit for bit.
TEST_F(ShippedDetector, Deterministic)
{
  const GoalDetection a = detectPlantAt(2.0, 0.0), b = detectPlantAt(2.0, 0.0);
  EXPECT_EQ(a.visible, b.visible);
  EXPECT_EQ(a.bearing, b.bearing);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.box.column_min, b.box.column_min);
}

// A green box (the colour detector's known limit) and nothing else: no detection.
TEST_F(ShippedDetector, RejectsAGreenBox)
{
  for (const double range : { 1.0, 2.0 })
  {
    auto world = worldAtOrigin();
    CameraAppearance look;
    Distractor box;
    box.x = kCameraX + range;
    box.length = box.width = box.height = 0.2;
    box.colour = Colour{ 0.1, 0.8, 0.2 };  // the plant's own green
    look.distractors.push_back(box);
    CameraFrame frame;
    world->renderCamera(cameraOn(), look, frame);
    EXPECT_FALSE(detector_.detect(frame, cameraOn()).visible) << range << " m";
  }
}

TEST_F(ShippedDetector, WrongFrameSizeIsAClearError)
{
  CameraConfig small = cameraOn();
  small.width = 80;
  small.height = 64;
  CameraFrame frame;
  frame.width = 80;
  frame.height = 64;
  frame.rgb.assign(80 * 64 * 3, 0);
  frame.depth.assign(80 * 64, 1.0f);
  EXPECT_NE(test::exceptionMessageOf([&] { detector_.detect(frame, small); })
                .find("a frame of 80 x 64 px, expected the network's 160 x 120 px"),
            std::string::npos);
  frame.rgb.resize(10);
  EXPECT_THROW(detector_.detect(frame, small), std::invalid_argument);
}

TEST(LearnedGoalDetector, BadWeightsFilesAreClearErrors)
{
  const std::string missing = "/nonexistent/goal_detector.pt";
  EXPECT_NE(test::exceptionMessageOf([&] { LearnedGoalDetector::load(missing); }).find(missing + ": the learned goal detector's weights "
                                                                                "file is missing"),
            std::string::npos);
  const std::string text = (std::filesystem::temp_directory_path() / "snake_not_weights.pt").string();
  std::ofstream(text) << "not weights\n";
  EXPECT_NE(test::exceptionMessageOf([&] { LearnedGoalDetector::load(text); }).find(text + ": cannot read the learned goal detector's"),
            std::string::npos);
  std::filesystem::remove(text);
  EXPECT_NE(test::exceptionMessageOf([] { LearnedGoalDetector(100, 120, 1); })
                .find("image size 100 x 120 is invalid: expected positive multiples of 8 px"),
            std::string::npos);
}

// Saved and loaded: the same outputs (weights, size and threshold travel in the file).
TEST(LearnedGoalDetector, SaveLoadRoundTrip)
{
  configureTorchThreads(1, 1);
  LearnedGoalDetector fresh(32, 24, 3);
  fresh.setThreshold(0.01);  // an untrained network: let some cell through
  const std::string path = (std::filesystem::temp_directory_path() / "snake_detector_round_trip.pt").string();
  fresh.save(path);
  const LearnedGoalDetector back = LearnedGoalDetector::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.width(), 32);
  EXPECT_EQ(back.height(), 24);
  EXPECT_DOUBLE_EQ(back.threshold(), 0.01);
  CameraConfig camera = cameraOn();
  camera.width = 32;
  camera.height = 24;
  CameraFrame frame;
  frame.width = 32;
  frame.height = 24;
  for (int i = 0; i < 32 * 24 * 3; ++i)
    frame.rgb.push_back(static_cast<std::uint8_t>((i * 37) % 256));
  frame.depth.assign(32 * 24, 1.0f);
  const GoalDetection a = fresh.detect(frame, camera), b = back.detect(frame, camera);
  EXPECT_EQ(a.visible, b.visible);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_EQ(a.bearing, b.bearing);
  // What a policy trained with it records: the same weights read back give the same digest, others another.
  const YAML::Node described = back.describe();
  EXPECT_EQ(described["kind"].as<std::string>(), "learned");
  EXPECT_EQ(described["width"].as<int>(), 32);
  EXPECT_EQ(described["threshold"].as<double>(), 0.01);
  EXPECT_EQ(described["weights_fnv1a64"].as<std::string>().size(), 16u);
  EXPECT_EQ(described["weights_fnv1a64"].as<std::string>(), fresh.describe()["weights_fnv1a64"].as<std::string>());
  EXPECT_NE(described["weights_fnv1a64"].as<std::string>(),
            LearnedGoalDetector(32, 24, 4).describe()["weights_fnv1a64"].as<std::string>());
}

/// A data set of 32 x 24 frames in `dir`: frame i shows a green bar 2 px wide and 8 tall on a grey ground (1 m
/// away, the rest 3 m) at column 4 + 3 (i / 2) when i is even (i < 16), nothing when i is odd.
DetectorDataset barDataset(const std::string& dir, int frames)
{
  test::createEmptyDetectorDataset(dir, 32, 24);
  for (int i = 0; i < frames; ++i)
  {
    CameraFrame frame;
    frame.width = 32;
    frame.height = 24;
    frame.rgb.assign(32 * 24 * 3, 120);
    frame.depth.assign(32 * 24, 3.0f);
    DetectorLabel label;
    label.image = "f" + std::to_string(i) + ".ppm";
    label.depth = "f" + std::to_string(i) + ".pgm";
    label.visible = i % 2 == 0;
    if (label.visible)
    {
      const int column = 4 + 3 * (i / 2);
      label.box = PixelBox{ column, column + 1, 8, 15 };
      for (int v = 8; v <= 15; ++v)
        for (int u = column; u <= column + 1; ++u)
        {
          const std::size_t at = static_cast<std::size_t>(v * 32 + u);
          frame.rgb[3 * at] = 30;
          frame.rgb[3 * at + 1] = 200;
          frame.rgb[3 * at + 2] = 40;
          frame.depth[at] = 1.0f;
        }
    }
    appendDetectorSample(dir, label, frame);
  }
  return readDetectorDataset(dir);
}

// Training: a seed gives the same weights twice; photometric jitter gives others (and the same twice); bad
// settings name the key. The network learns the bars: it finds them and nothing in the empty frames.
TEST(LearnedDetectorTraining, DeterministicJitteredAndLearns)
{
  configureTorchThreads(1, 1);
  const std::string dir = (std::filesystem::temp_directory_path() / "snake_detector_bars").string();
  const DetectorDataset bars = barDataset(dir, 16);
  LearnedDetectorTraining training;
  training.epochs = 3;
  training.batch_size = 4;
  std::ostringstream log;
  auto trained = [&](const LearnedDetectorTraining& t) {
    LearnedGoalDetector detector(32, 24, 5);
    trainLearnedGoalDetector(detector, bars, t, log);
    return detector;
  };
  auto digest = [](const LearnedGoalDetector& d) { return d.describe()["weights_fnv1a64"].as<std::string>(); };
  const LearnedGoalDetector plain = trained(training);
  EXPECT_EQ(digest(plain), digest(trained(training)));
  LearnedDetectorTraining jitter = training;
  jitter.brightness_jitter = 0.2;
  jitter.colour_jitter = 0.1;
  const LearnedGoalDetector lit = trained(jitter);
  EXPECT_NE(digest(lit), digest(plain));
  EXPECT_EQ(digest(lit), digest(trained(jitter)));

  LearnedDetectorTraining longer = jitter;
  longer.epochs = 150;
  longer.learning_rate = 5e-3;
  const LearnedGoalDetector learnt = trained(longer);
  {
    const LearnedGoalDetector* detector = &learnt;
    int right = 0;
    for (const DetectorLabel& label : bars.labels)
    {
      const GoalDetection d = detector->detect(readDetectorFrame(bars, label), bars.camera);
      const bool on_bar = d.visible && d.box.column_max >= label.box.column_min - 1 &&
                          d.box.column_min <= label.box.column_max + 1;
      right += label.visible ? (on_bar ? 1 : 0) : (d.visible ? 0 : 1);
    }
    std::cout << "[measured] the trained network is right on " << right << " of 16 frames\n";
    EXPECT_GE(right, 15) << log.str();
  }
  std::filesystem::remove_all(dir);

  LearnedDetectorTraining bad = training;
  bad.brightness_jitter = 0.6;
  EXPECT_NE(test::exceptionMessageOf([&] { bad.validate(); })
                .find("key 'brightness_jitter': value 0.600000 is invalid: expected 0..0.5"),
            std::string::npos);
  bad = training;
  bad.colour_jitter = -0.1;
  EXPECT_NE(test::exceptionMessageOf([&] { bad.validate(); }).find("key 'colour_jitter'"), std::string::npos);
}

RunConfig cameraSensingRun(const std::string& overrides)
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.terrain = "mud";
  sources.override_files = { sources.config_dir + "/camera_sensing.yaml" };
  sources.overrides = YAML::Load(overrides);
  sources.overrides_source = "test";
  return loadRunConfig(sources);
}

// task.camera_sensing.detector learned: the task steers by the learned detector's detections, which only the
// agent layer installs; its record names it; wrong weights are clear errors naming the key and the file.
TEST(LearnedDetectorInTheTask, InstalledByTheAgentLayerAndRecorded)
{
  configureTorchThreads(1, 1);
  const RunConfig run = cameraSensingRun("{task: {camera_sensing: {detector: learned}}}");
  EXPECT_EQ(goalDetectorWeightsPath(run), std::string(SNAKE_DDQN_SOURCE_DIR) + "/models/goal_detector.pt");
  const std::unique_ptr<SnakeTask> bare = makeTask(run);
  const std::string refused = test::exceptionMessageOf([&] { bare->reset(1); });
  EXPECT_NE(refused.find("'learned' needs the learned detector"), std::string::npos) << refused;

  const std::unique_ptr<SnakeTask> task = makeTask(run), validation = makeTask(run);
  installGoalDetector(run, { task.get(), nullptr, validation.get() });
  EXPECT_EQ(validation->sensingRecord(), task->sensingRecord()) << "every task given gets the learned detector";
  EXPECT_EQ(YAML::Load(task->sensingRecord())["detector"]["kind"].as<std::string>(), "learned");
  EXPECT_EQ(YAML::Load(task->sensingRecord())["detector"]["weights_fnv1a64"].as<std::string>(),
            LearnedGoalDetector::load(kShippedWeights).describe()["weights_fnv1a64"].as<std::string>());
  const std::unique_ptr<SnakeTask> colour = makeTask(cameraSensingRun("{}"));
  installGoalDetector(cameraSensingRun("{}"), { colour.get() });  // the colour default: left as it is
  EXPECT_EQ(YAML::Load(colour->sensingRecord())["detector"]["kind"].as<std::string>(), "colour");

  // The same episode with each detector: the physics and the reward are the simulator's, so they agree action
  // for action; only what the observation says of the goal may differ.
  int seen = 0, seen_by_colour = 0, frames = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
  {
    task->reset(seed);
    colour->reset(seed);
    for (int step = 0; step < 6; ++step)
    {
      const StepResult a = task->step(1), b = colour->step(1);
      ASSERT_FALSE(a.failed);
      EXPECT_EQ(a.reward, b.reward) << "seed " << seed << " step " << step;
      ++frames;
      seen += task->lastDetection().visible ? 1 : 0;
      seen_by_colour += colour->lastDetection().visible ? 1 : 0;
      if (a.terminated)
        break;
    }
  }
  std::cout << "[measured] in " << frames << " frames the learned detector saw the goal in " << seen
            << ", the colour one in " << seen_by_colour << "\n";
  EXPECT_GT(seen, 0) << "the learned detector steers the task";

  std::string e = test::exceptionMessageOf(
      [&] { installGoalDetector(cameraSensingRun("{task: {camera_sensing: {detector: learned, "
                                                   "detector_weights: /nonexistent/w.pt}}}"),
                                  { task.get() }); });
  EXPECT_NE(e.find("key 'detector_weights': value '/nonexistent/w.pt'"), std::string::npos) << e;
  e = test::exceptionMessageOf(
      [&] { installGoalDetector(cameraSensingRun("{task: {camera_sensing: {detector: learned}}, "
                                                   "camera: {width: 80, height: 64}}"),
                                  { task.get() }); });
  EXPECT_NE(e.find("expected weights for the camera's 80 x 64 px images; they are for 160 x 120 px"),
            std::string::npos)
      << e;
  e = test::exceptionMessageOf([&] { cameraSensingRun("{task: {camera_sensing: {detector: neural}}}"); });
  EXPECT_NE(e.find("'detector'"), std::string::npos) << e;
  EXPECT_NE(e.find("'neural'"), std::string::npos) << e;
}

}  // namespace
}  // namespace snake_ddqn
