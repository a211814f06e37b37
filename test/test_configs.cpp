// The shipped config/*.yaml files load, and bad snake, gait and terrain input is rejected clearly.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

#include <dirent.h>

#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/rl/navigation/navigation_config.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"
#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/terrain/terrain_sweep.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/sim/terrain.h"

#include "config_test_util.h"

using snake_ddqn::ConfigError;
using snake_ddqn::parseYamlText;

namespace
{
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

/// The package's run on `terrain` with the override file `path` merged over it.
snake_ddqn::RunConfig runWithOverrideFile(const std::string& path, const std::string& terrain = "mud")
{
  snake_ddqn::RunSources sources;
  sources.config_dir = kConfigDir;
  sources.terrain = terrain;
  sources.override_files = { path };
  return snake_ddqn::loadRunConfig(sources);
}

}  // namespace

// Every YAML file shipped in config/ is loaded by its own loader: a new file without a loader fails here.
TEST(ShippedConfig, EveryYamlFileLoads)
{
  DIR* dir = opendir(kConfigDir.c_str());
  ASSERT_NE(dir, nullptr) << kConfigDir;
  int loaded = 0;
  for (dirent* entry = readdir(dir); entry != nullptr; entry = readdir(dir))
  {
    const std::string name = entry->d_name;
    if (name.size() < 5 || name.substr(name.size() - 5) != ".yaml")
      continue;
    const std::string path = kConfigDir + "/" + name;
    SCOPED_TRACE(path);
    if (name == "snake.yaml")
      EXPECT_NO_THROW(snake_ddqn::loadSnakeConfig(path));
    else if (name == "gaits.yaml")
      EXPECT_NO_THROW(snake_ddqn::loadGaitConfig(path));
    else if (name == "terrains.yaml")
      EXPECT_NO_THROW(snake_ddqn::TerrainLibrary::load(path));
    else if (name == "task.yaml")
      EXPECT_NO_THROW(snake_ddqn::loadTaskConfig(path));
    else if (name == "ddqn.yaml")
    {
      snake_ddqn::AgentConfig agent;
      snake_ddqn::TrainingConfig training;
      EXPECT_NO_THROW(snake_ddqn::loadDdqnConfig(path, agent, training));
    }
    else if (name == "obstacles.yaml")
      EXPECT_NO_THROW(snake_ddqn::ObstacleLayoutLibrary::load(path));
    else if (name == "sweep.yaml")
      EXPECT_NO_THROW(snake_ddqn::loadSweepConfig(path));
    else if (name == "randomised.yaml" || name == "observation_history.yaml" ||
             name == "generalising.yaml")  // override files of a run
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path, "default");
      if (name == "randomised.yaml")
        EXPECT_TRUE(run.terrain_randomisation.enabled());
      else
        EXPECT_EQ(run.task.observation, snake_ddqn::TaskObservation::HISTORY);
      if (name == "generalising.yaml")
      {
        EXPECT_EQ(run.training.demonstration_episodes, 150);
        EXPECT_EQ(run.training.demonstrator, "heuristic");
        EXPECT_EQ(run.training.model_selection, snake_ddqn::ModelSelection::VALIDATION);
      }
    }
    else if (name == "navigation.yaml")
    {
      // The shipped file holds the defaults: a config directory without it (loadRunConfig) runs the same.
      const snake_ddqn::NavigationConfig shipped = snake_ddqn::loadNavigationConfig(path);
      YAML::Emitter file, defaults;
      file << snake_ddqn::navigationConfigToYaml(shipped);
      defaults << snake_ddqn::navigationConfigToYaml(snake_ddqn::NavigationConfig());
      EXPECT_EQ(std::string(file.c_str()), std::string(defaults.c_str()));
      EXPECT_FALSE(shipped.enabled);
    }
    else if (name == "camera.yaml")
    {
      // The shipped file holds the defaults, the camera off.
      const snake_ddqn::CameraConfig shipped = snake_ddqn::loadCameraConfig(path);
      YAML::Emitter file, defaults;
      file << snake_ddqn::cameraConfigToYaml(shipped);
      defaults << snake_ddqn::cameraConfigToYaml(snake_ddqn::CameraConfig());
      EXPECT_EQ(std::string(file.c_str()), std::string(defaults.c_str()));
      EXPECT_FALSE(shipped.enabled);
    }
    else if (name == "camera_on.yaml")  // the override file that switches the camera on
    {
      EXPECT_TRUE(runWithOverrideFile(path).camera.enabled);
    }
    else if (name == "camera_sensing.yaml")  // the camera on and the observation's beta from its detections
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.camera.enabled);
      EXPECT_EQ(run.task.goal_sensing, snake_ddqn::GoalSensing::CAMERA);
      EXPECT_EQ(run.task.camera_sensing.detector, snake_ddqn::GoalDetectorKind::COLOUR);
    }
    else if (name == "camera_sensing_learned.yaml")  // the same with the learned detector
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.camera.enabled);
      EXPECT_EQ(run.task.goal_sensing, snake_ddqn::GoalSensing::CAMERA);
      EXPECT_EQ(run.task.camera_sensing.detector, snake_ddqn::GoalDetectorKind::LEARNED);
      EXPECT_EQ(run.task.camera_sensing.detector_weights, "");
    }
    else if (name == "camera_sensing_randomised.yaml")  // camera sensing, best.pt by validation (drawn terrains)
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.camera.enabled);
      EXPECT_EQ(run.task.goal_sensing, snake_ddqn::GoalSensing::CAMERA);
      EXPECT_EQ(run.training.model_selection, snake_ddqn::ModelSelection::VALIDATION);
    }
    else if (name == "camera_sensing_demonstrations.yaml")  // camera, 150 demonstrations, best.pt by validation
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.camera.enabled);
      EXPECT_EQ(run.task.goal_sensing, snake_ddqn::GoalSensing::CAMERA);
      EXPECT_EQ(run.training.demonstration_episodes, 150);
      EXPECT_EQ(run.training.demonstrator, "heuristic");
      EXPECT_EQ(run.training.model_selection, snake_ddqn::ModelSelection::VALIDATION);
    }
    else if (name == "planner.yaml")  // the override file that switches the planner on
    {
      EXPECT_TRUE(runWithOverrideFile(path).navigation.enabled);
    }
    else if (name == "planner_long_walls.yaml")  // the planner on, and training among long walls
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.navigation.enabled);
      EXPECT_EQ(run.task.obstacles, "random_long_walls");
    }
    else if (name == "planner_mixed_walls.yaml")  // the planner on, and training among long walls and lanes
    {
      const snake_ddqn::RunConfig run = runWithOverrideFile(path);
      EXPECT_TRUE(run.navigation.enabled);
      ASSERT_TRUE(run.obstacle_layout.has_value());
      ASSERT_NE(run.obstacle_layout->mixture(), nullptr);
      EXPECT_EQ(run.obstacle_layout->mixture()->names.size(), 2u);
    }
    else if (name == "machines.example.yaml")
      continue;  // scripts/machines.py reads it; test_run_machines loads it
    else
      ADD_FAILURE() << "no loader test for shipped config file " << name;
    ++loaded;
  }
  closedir(dir);
  EXPECT_EQ(loaded, 20);
}

TEST(ShippedConfig, SnakeYamlLoadsWithThePaperRobot)
{
  const auto config = snake_ddqn::loadSnakeConfig(kConfigDir + "/snake.yaml");
  EXPECT_EQ(config.body.link_count, 11);
  EXPECT_EQ(config.jointCount(), 10);
  EXPECT_NEAR(config.physics.time_step, 1.0 / 120.0, 1e-12);
  EXPECT_TRUE(config.physics.momentum_correction);
}

TEST(ShippedConfig, GaitsYamlHasTheThreeGaitsInActionOrder)
{
  const auto config = snake_ddqn::loadGaitConfig(kConfigDir + "/gaits.yaml");
  ASSERT_EQ(config.gaits.size(), 3u);
  EXPECT_EQ(config.gaits[0].name, "rectilinear");
  EXPECT_EQ(config.gaits[1].name, "left_serpentine");
  EXPECT_EQ(config.gaits[2].name, "right_serpentine");
  // Left and right turn by offsets of opposite sign.
  EXPECT_GT(config.gaits[1].yaw.offset, 0.0);
  EXPECT_LT(config.gaits[2].yaw.offset, 0.0);
}

TEST(ShippedConfig, TerrainsYamlHasTheFivePaperTerrains)
{
  const auto library = snake_ddqn::TerrainLibrary::load(kConfigDir + "/terrains.yaml");
  for (const std::string name : { "concrete", "default", "metallic", "mud", "wooden" })
    EXPECT_EQ(library.get(name).name, name);
}

TEST(ShippedConfig, TerrainsReallyDiffer)
{
  const auto library = snake_ddqn::TerrainLibrary::load(kConfigDir + "/terrains.yaml");
  const auto names = library.names();
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
    {
      const auto& a = library.get(names[i]);
      const auto& b = library.get(names[j]);
      const bool same = a.friction == b.friction && a.anisotropy_along == b.anisotropy_along &&
                        a.anisotropy_side == b.anisotropy_side && a.linear_damping == b.linear_damping &&
                        a.contact_stiffness == b.contact_stiffness && a.restitution == b.restitution;
      EXPECT_FALSE(same) << names[i] << " and " << names[j] << " have the same contact parameters";
    }
}

TEST(TerrainLibrary, UnknownTerrainListsTheKnownOnes)
{
  const auto library = snake_ddqn::TerrainLibrary::load(kConfigDir + "/terrains.yaml");
  const std::string message = errorOf([&] { library.get("sand"); });
  expectContains(message, "unknown terrain 'sand'");
  for (const std::string name : { "concrete", "default", "metallic", "mud", "wooden" })
    expectContains(message, name);
  expectContains(errorOf([&] { library.get("wodden"); }), "did you mean 'wooden'");
}

/// A well-formed terrains file of `count` entries (about 23 bytes each: 20,000 make 460 kB).
std::string manyTerrains(int count)
{
  std::string text = "terrains:\n";
  char line[64];
  for (int i = 0; i < count; ++i)
  {
    std::snprintf(line, sizeof(line), "  t%05d: {friction: 0.5}\n", i);
    text += line;
  }
  return text;
}

/// Fastest of three loads of `text` as a terrains file [s].
double loadSeconds(const std::string& text)
{
  double best = 1e9;
  for (int rep = 0; rep < 3; ++rep)
  {
    const auto start = std::chrono::steady_clock::now();
    snake_ddqn::TerrainLibrary::fromYaml(parseYamlText(text, "many.yaml"), "many.yaml");
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

TEST(TerrainLibrary, LoadingIsLinearInTheNumberOfTerrains)
{
  // Ten times the entries take about ten times as long; the quadratic loader this replaces took 100 times
  // as long (18 s for 20,000 entries). A ratio, not an absolute time: the machine may be busy.
  const double small = loadSeconds(manyTerrains(2000));
  const double large = loadSeconds(manyTerrains(20000));
  EXPECT_LT(large, 30.0 * small) << "2,000 terrains: " << small << " s, 20,000: " << large << " s";
}

TEST(TerrainLibrary, AnUnknownNameAmongManyGivesABoundedMessage)
{
  const auto library =
      snake_ddqn::TerrainLibrary::fromYaml(parseYamlText(manyTerrains(20000), "many.yaml"), "many.yaml");
  EXPECT_EQ(library.names().size(), 20000u);
  const std::string message = errorOf([&] { library.get("lava"); });
  expectContains(message, "unknown terrain 'lava'");
  expectContains(message, "t00000, t00001");
  expectContains(message, "... and " + std::to_string(20000 - snake_ddqn::kMaxListedNames) + " more");
  EXPECT_LT(message.size(), 1000u) << message;
  expectContains(errorOf([&] { library.get("t0001"); }), "did you mean 't0");
}

TEST(TerrainLibrary, AUserFileDefinesItsOwnTerrain)
{
  const auto library = snake_ddqn::TerrainLibrary::fromYaml(
      parseYamlText("terrains:\n  ice:\n    friction: 0.05\n    anisotropy_along: 0.5\n", "mine.yaml"), "mine.yaml");
  EXPECT_DOUBLE_EQ(library.get("ice").friction, 0.05);
  EXPECT_DOUBLE_EQ(library.get("ice").anisotropy_along, 0.5);
  EXPECT_EQ(library.names(), std::vector<std::string>{ "ice" });
}

TEST(TerrainLibrary, BadTerrainValuesNameTheKey)
{
  const auto load = [](const std::string& text) {
    return errorOf([&] { snake_ddqn::TerrainLibrary::fromYaml(parseYamlText(text, "t.yaml"), "t.yaml"); });
  };
  expectContains(load("terrains:\n  ice:\n    friction: -1\n"), "t.yaml: terrains: ice: key 'friction'");
  expectContains(load("terrains:\n  ice:\n    fricton: 0.3\n"), "did you mean 'friction'");
  expectContains(load("terrains:\n  ice:\n    contact_stiffness: 100\n"), "contact_damping");
  expectContains(load("terrains: {}\n"), "no terrain defined");
  expectContains(load("terrain:\n  ice: {}\n"), "unknown key 'terrain'");
}

TEST(SnakeConfig, OutOfRangeAndUnknownKeysAreRejected)
{
  const auto load = [](const std::string& text) {
    return errorOf([&] { snake_ddqn::snakeConfigFromYaml(parseYamlText(text, "s.yaml"), "s.yaml"); });
  };
  expectContains(load("body:\n  link_count: 1\n"), "s.yaml: body: key 'link_count': value '1'");
  expectContains(load("physics:\n  time_step: 0\n"), "key 'time_step'");
  expectContains(load("physics:\n  solver_iterations: ten\n"), "value 'ten'");
  expectContains(load("body:\n  link_mas: 0.2\n"), "did you mean 'link_mass'");
  expectContains(load("bodies: {}\n"), "unknown key 'bodies'");
}

TEST(GaitConfig, MissingGaitsAndBadValuesAreRejected)
{
  const auto load = [](const std::string& text) {
    return errorOf([&] { snake_ddqn::gaitConfigFromYaml(parseYamlText(text, "g.yaml"), "g.yaml"); });
  };
  const std::string gaits =
      "gaits:\n  rectilinear: {}\n  left_serpentine: {}\n  right_serpentine: {}\n";
  EXPECT_EQ(load(gaits), "");
  expectContains(load("gaits:\n  rectilinear: {}\n"), "missing gait 'left_serpentine'");
  expectContains(load(gaits + "  sidewinding: {}\n"), "unknown key 'sidewinding'");
  expectContains(load("frequency: -1\n" + gaits), "key 'frequency'");
  expectContains(load("action_duration: 1.0\ntransition_time: 2.0\n" + gaits), "key 'transition_time'");
  expectContains(load("gaits:\n  rectilinear: {pitch: {amplitude: 9}}\n  left_serpentine: {}\n  right_serpentine: {}\n"),
                 "g.yaml: gaits: rectilinear: pitch: key 'amplitude'");
}

TEST(GaitNames, RoundTripAndUnknownIsAnError)
{
  for (int a = 0; a < snake_ddqn::kGaitCount; ++a)
  {
    const auto gait = static_cast<snake_ddqn::Gait>(a);
    EXPECT_EQ(snake_ddqn::gaitFromName(snake_ddqn::gaitName(gait)), gait);
  }
  expectContains(errorOf([] { snake_ddqn::gaitFromName("sidewinding"); }), "rectilinear");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
