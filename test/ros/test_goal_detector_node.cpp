// goal_detector_node's parameters (defaults from config/camera.yaml, overrides, every error naming its key) and
// its pairing of colour and depth images by stamp (bounded, the unmatched counted). No master.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/ros/goal_detector_params.h"
#include "snake_ddqn/ros/stamp_pairing.h"

namespace snake_ddqn
{
namespace
{
NodeDefaults defaults()
{
  NodeDefaults d;
  d.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  d.models_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/models";
  return d;
}

GoalDetectorNodeParams read(const std::string& yaml)
{
  return goalDetectorNodeParamsFromYaml(YAML::Load(yaml), "/goal_detector_node", defaults());
}

/// The ConfigError's text for `yaml`, or "" if it reads.
std::string error(const std::string& yaml)
{
  try
  {
    read(yaml);
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

TEST(GoalDetectorNodeParams, DefaultsAreCameraYamlsMountAndPlant)
{
  const GoalDetectorNodeParams p = read("");
  EXPECT_EQ(p.detector, "colour");
  EXPECT_EQ(p.camera_file, defaults().config_dir + "/camera.yaml");
  EXPECT_EQ(p.queue_size, 5);
  EXPECT_EQ(p.mount_and_plant.mount.x, 0.05);  // config/camera.yaml
  EXPECT_EQ(p.mount_and_plant.mount.pitch, 0.0);
  EXPECT_EQ(p.mount_and_plant.plant.radius, 0.06);
  EXPECT_FALSE(p.mount_and_plant.intrinsics.has_value());  // the CameraInfo's come per frame
  EXPECT_NE(p.describe().find("detector: colour"), std::string::npos) << p.describe();
}

TEST(GoalDetectorNodeParams, MountAndPlantOverTheFile)
{
  // rosparam writes 10 as an int: a number either way.
  const GoalDetectorNodeParams p = read("mount: {pitch: 10, z: 0.02}\nplant: {radius: 0.1}\nqueue_size: 3\n");
  EXPECT_EQ(p.mount_and_plant.mount.pitch, 10.0);
  EXPECT_EQ(p.mount_and_plant.mount.z, 0.02);
  EXPECT_EQ(p.mount_and_plant.mount.x, 0.05);  // the file's
  EXPECT_EQ(p.mount_and_plant.plant.radius, 0.1);
  EXPECT_EQ(p.mount_and_plant.plant.height, 0.3);
  EXPECT_EQ(p.queue_size, 3);
}

TEST(GoalDetectorNodeParams, TheRunFilesCameraSectionsThenTheParameters)
{
  // test/ros/camera_on.yaml (camera.test's run) pitches the simulator's camera 10 deg down; ~mount wins over it.
  const std::string run = std::string(SNAKE_DDQN_SOURCE_DIR) + "/test/ros/camera_on.yaml";
  const std::string ddqn = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/ddqn.yaml";  // no camera section
  EXPECT_EQ(read("camera_overrides: [" + ddqn + ", " + run + "]\n").mount_and_plant.mount.pitch, 10.0);
  EXPECT_EQ(read("camera_overrides: [" + run + "]\nmount: {pitch: 5}\n").mount_and_plant.mount.pitch, 5.0);
  EXPECT_NE(error("camera_overrides: [/no/such/run.yaml]\n").find("/no/such/run.yaml"), std::string::npos);
}

TEST(GoalDetectorNodeParams, ErrorsNameTheKeyTheValueAndWhatWasExpected)
{
  const std::string detector = error("detector: yolo\n");
  EXPECT_NE(detector.find("rosparam /goal_detector_node"), std::string::npos) << detector;
  EXPECT_NE(detector.find("'detector'"), std::string::npos) << detector;
  EXPECT_NE(detector.find("yolo"), std::string::npos) << detector;
  EXPECT_NE(detector.find("colour"), std::string::npos) << detector;
  EXPECT_NE(detector.find("learned"), std::string::npos) << detector;
  const std::string queue = error("queue_size: 0\n");
  EXPECT_NE(queue.find("'queue_size'"), std::string::npos) << queue;
  EXPECT_NE(queue.find("[1, 100]"), std::string::npos) << queue;
  const std::string pitch = error("mount: {pitch: 95.0}\n");
  EXPECT_NE(pitch.find("pitch"), std::string::npos) << pitch;
  EXPECT_NE(pitch.find("95"), std::string::npos) << pitch;
  EXPECT_NE(error("mount: {pich: 1.0}\n").find("pich"), std::string::npos);
  EXPECT_NE(error("mount: 3\n").find("'mount'"), std::string::npos);
  EXPECT_NE(error("detectr: colour\n").find("detectr"), std::string::npos);
  EXPECT_NE(error("camera_file: /no/such/camera.yaml\n").find("/no/such/camera.yaml"), std::string::npos);
  EXPECT_NE(error("plant: {radius: 0.5, height: 0.2}\n").find("height"), std::string::npos);  // below radius
}

TEST(GoalDetectorNodeParams, TheFactoryBuildsEachNamedDetector)
{
  EXPECT_EQ(goalDetectorNames(), (std::vector<std::string>{ "colour", "learned" }));
  EXPECT_NE(dynamic_cast<ColourGoalDetector*>(makeGoalDetector(read("")).get()), nullptr);
  // The learned one from the shipped weights by default, its network at their 160 x 120.
  const GoalDetectorNodeParams learned = read("detector: learned\n");
  EXPECT_EQ(learned.weights, std::string(SNAKE_DDQN_SOURCE_DIR) + "/models/goal_detector.pt");
  const auto detector = makeGoalDetector(learned);
  const auto* network = dynamic_cast<LearnedGoalDetector*>(detector.get());
  ASSERT_NE(network, nullptr);
  EXPECT_EQ(network->width(), 160);
  EXPECT_EQ(network->height(), 120);
  // Weights that cannot be read: the key and the file named.
  GoalDetectorNodeParams missing = learned;
  missing.weights = "/no/such/detector.pt";
  try
  {
    makeGoalDetector(missing);
    ADD_FAILURE() << "no error for " << missing.weights;
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("key 'weights': value '/no/such/detector.pt'"), std::string::npos) << e.what();
  }
  GoalDetectorNodeParams unknown = learned;
  unknown.detector = "yolo";
  EXPECT_THROW(makeGoalDetector(unknown), ConfigError);
}

TEST(StampPairing, PairsIdenticalStampsInEitherOrder)
{
  StampPairing<char, int> pairing(5);
  EXPECT_FALSE(pairing.addA(100, 'a'));
  const auto first = pairing.addB(100, 1);  // depth after colour
  ASSERT_TRUE(first);
  EXPECT_EQ(first->first, 'a');
  EXPECT_EQ(first->second, 1);
  EXPECT_FALSE(pairing.addB(200, 2));
  const auto second = pairing.addA(200, 'b');  // colour after depth
  ASSERT_TRUE(second);
  EXPECT_EQ(second->first, 'b');
  EXPECT_EQ(second->second, 2);
  EXPECT_EQ(pairing.waitingA() + pairing.waitingB(), 0u);
  EXPECT_EQ(pairing.droppedA() + pairing.droppedB(), 0);
}

TEST(StampPairing, OlderUnmatchedAreDroppedAndCounted)
{
  StampPairing<char, int> pairing(5);
  EXPECT_FALSE(pairing.addA(100, 'a'));  // its depth is lost
  EXPECT_FALSE(pairing.addA(200, 'b'));
  EXPECT_FALSE(pairing.addB(150, 9));    // its colour is lost
  const auto pair = pairing.addB(200, 2);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->first, 'b');
  EXPECT_EQ(pairing.droppedA(), 1);  // 100
  EXPECT_EQ(pairing.droppedB(), 1);  // 150
  EXPECT_EQ(pairing.waitingA() + pairing.waitingB(), 0u);
}

TEST(StampPairing, TheQueueIsBounded)
{
  StampPairing<char, int> pairing(2);
  for (std::uint64_t stamp = 1; stamp <= 5; ++stamp)
    EXPECT_FALSE(pairing.addA(stamp, 'x'));  // no depth ever comes
  EXPECT_EQ(pairing.waitingA(), 2u);
  EXPECT_EQ(pairing.droppedA(), 3);
  EXPECT_FALSE(pairing.addB(1, 1));  // its colour was pushed out: it waits (and will be dropped in turn)
  EXPECT_TRUE(pairing.addB(5, 5));
  EXPECT_EQ(pairing.droppedB(), 1);
  EXPECT_EQ(pairing.droppedA(), 4);  // 4 went unmatched when 5 met its depth
}

}  // namespace
}  // namespace snake_ddqn
