// loadRunConfig: a whole run from a config directory, override files and a mapping of overrides, merged in
// that order, validated once, with the values in effect.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "snake_ddqn/rl/training/run_config.h"

#include "config_test_util.h"

namespace snake_ddqn
{
namespace
{
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

class RunConfigTest : public ::testing::Test
{
protected:
  RunConfigTest()
    : dir_(std::filesystem::temp_directory_path() / ("snake_ddqn_run_config_" + std::to_string(::getpid())))
  {
    std::filesystem::create_directories(dir_);
  }
  ~RunConfigTest() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) const
  {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  static RunSources shipped()
  {
    RunSources sources;
    sources.config_dir = kConfigDir;
    return sources;
  }

  std::filesystem::path dir_;
};

TEST_F(RunConfigTest, TheShippedDirectoryGivesThePapersRun)
{
  const RunConfig run = loadRunConfig(shipped());
  EXPECT_EQ(run.terrain_name, "mud");
  EXPECT_EQ(run.terrain.name, "mud");
  EXPECT_EQ(run.terrains.names().size(), 5u);
  EXPECT_EQ(run.training.episodes, 662);
  EXPECT_EQ(run.agent.batch_size, 64);
  EXPECT_EQ(run.snake.body.link_count, 11);
  EXPECT_EQ(run.gaits.gaits.size(), 3u);
  EXPECT_DOUBLE_EQ(run.task.goal_radius, 1.0);
  EXPECT_TRUE(std::filesystem::path(run.terrains_file).is_absolute());
}

TEST_F(RunConfigTest, OverrideFilesThenTheMappingAreMergedInOrder)
{
  RunSources sources = shipped();
  sources.override_files = { file("a.yaml", "training: {episodes: 3, seed: 7}\nsnake: {physics: {solver_iterations: 9}}\n"),
                             file("b.yaml", "training: {episodes: 4}\nterrains: {mud: {friction: 0.25}}\n") };
  sources.overrides = YAML::Load("{training: {episodes: 5}, task: {goal_radius: 0.5}}");
  sources.overrides_source = "rosparam /node";
  const RunConfig run = loadRunConfig(sources);
  EXPECT_EQ(run.training.episodes, 5);  // the mapping last
  EXPECT_EQ(run.training.seed, 7u);     // a.yaml's, not overridden later
  EXPECT_EQ(run.training.max_episode_steps, 100);  // ddqn.yaml's
  EXPECT_EQ(run.snake.physics.solver_iterations, 9);
  EXPECT_DOUBLE_EQ(run.task.goal_radius, 0.5);
  EXPECT_DOUBLE_EQ(run.terrain.friction, 0.25);
  EXPECT_DOUBLE_EQ(run.terrains.get("mud").anisotropy_along, loadRunConfig(shipped()).terrain.anisotropy_along);
}

TEST_F(RunConfigTest, ErrorsNameTheFileAndTheOverride)
{
  RunSources sources = shipped();
  const std::string bad = file("bad.yaml", "agent: {gamma: 1.5}\n");
  sources.override_files = { bad };
  std::string e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "ddqn.yaml with " + bad + ": agent over it");
  expectContains(e, "'gamma'");
  expectContains(e, "'1.5'");

  sources.override_files = { file("typo.yaml", "trainig: {episodes: 3}\n") };
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "unknown key 'trainig'");
  expectContains(e, "did you mean 'training'");

  sources = shipped();
  sources.overrides = YAML::Load("{snake: {physics: {time_stepp: 0.01}}}");
  sources.overrides_source = "rosparam /node";
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "rosparam /node/snake over it");
  expectContains(e, "time_stepp");

  sources = shipped();
  sources.terrain = "lava";
  sources.terrain_context = "rosparam /node: key 'terrain'";
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "rosparam /node: key 'terrain'");
  expectContains(e, "unknown terrain 'lava'");
  expectContains(e, "wooden");
}

// The navigation section: over navigation.yaml (the planner off), switched on by config/planner.yaml, read and
// checked once; without navigation.yaml in the config directory its defaults, overrides still merged.
TEST_F(RunConfigTest, TheNavigationSectionIsOffByDefaultAndItsErrorsNameKeyValueAndExpectation)
{
  EXPECT_FALSE(loadRunConfig(shipped()).navigation.enabled);
  RunSources sources = shipped();
  sources.override_files = { kConfigDir + "/planner.yaml" };
  sources.overrides = YAML::Load("{navigation: {planner: {lookahead: 1.5}}}");
  sources.overrides_source = "rosparam /node";
  const RunConfig on = loadRunConfig(sources);
  EXPECT_TRUE(on.navigation.enabled);
  EXPECT_DOUBLE_EQ(on.navigation.planner.lookahead, 1.5);
  EXPECT_DOUBLE_EQ(on.navigation.planner.turn_radius, 0.75);  // navigation.yaml's, kept
  expectContains(on.describe(), "navigation:");

  sources = shipped();
  sources.override_files = { file("zero.yaml", "navigation: {following: {no_progress_actions: 0}}\n") };
  std::string e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "navigation.yaml with " + (dir_ / "zero.yaml").string() + ": navigation over it");
  expectContains(e, "'no_progress_actions'");
  expectContains(e, "'0'");
  expectContains(e, "expected");

  sources.override_files = { file("typo.yaml", "navigation: {planner: {lookahed: 2.0}}\n") };
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "lookahed");
  expectContains(e, "did you mean 'lookahead'");

  // A config directory without navigation.yaml: the defaults, with the overrides over them.
  const std::string bare = (dir_ / "bare").string();
  std::filesystem::create_directories(bare);
  for (const char* name : { "snake.yaml", "gaits.yaml", "task.yaml", "ddqn.yaml", "terrains.yaml" })
    std::filesystem::copy_file(kConfigDir + "/" + name, bare + "/" + name);
  RunSources without;
  without.config_dir = bare;
  EXPECT_FALSE(loadRunConfig(without).navigation.enabled);
  without.override_files = { kConfigDir + "/planner.yaml" };
  EXPECT_TRUE(loadRunConfig(without).navigation.enabled);
}

// The camera section: over camera.yaml (off), switched on by config/camera_on.yaml, its errors naming the file,
// key, value and expectation; without camera.yaml in the config directory its defaults.
TEST_F(RunConfigTest, TheCameraSectionIsOffByDefaultAndItsErrorsNameKeyValueAndExpectation)
{
  EXPECT_FALSE(loadRunConfig(shipped()).camera.enabled);
  RunSources sources = shipped();
  sources.override_files = { kConfigDir + "/camera_on.yaml" };
  sources.overrides = YAML::Load("{camera: {width: 80, mount: {pitch: 5}}}");
  sources.overrides_source = "rosparam /node";
  const RunConfig on = loadRunConfig(sources);
  EXPECT_TRUE(on.camera.enabled);
  EXPECT_EQ(on.camera.width, 80);
  EXPECT_EQ(on.camera.height, 120);  // camera.yaml's, kept
  EXPECT_DOUBLE_EQ(on.camera.mount.pitch, 5.0);
  expectContains(on.describe(), "camera:");

  sources = shipped();
  sources.override_files = { file("far.yaml", "camera: {near: 1.0, far: 0.5}\n") };
  const std::string e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "camera.yaml with " + (dir_ / "far.yaml").string());
  expectContains(e, "key 'far': value '0.5' is invalid: expected more than near");

  const std::string bare = (dir_ / "bare_camera").string();
  std::filesystem::create_directories(bare);
  for (const char* name : { "snake.yaml", "gaits.yaml", "task.yaml", "ddqn.yaml", "terrains.yaml" })
    std::filesystem::copy_file(kConfigDir + "/" + name, bare + "/" + name);
  RunSources without;
  without.config_dir = bare;
  EXPECT_FALSE(loadRunConfig(without).camera.enabled);
  without.override_files = { kConfigDir + "/camera_on.yaml" };
  EXPECT_TRUE(loadRunConfig(without).camera.enabled);
}

TEST_F(RunConfigTest, ThePreviousPhysicsModelIsSelectedByName)
{
  const RunConfig now = loadRunConfig(shipped());
  EXPECT_EQ(now.model_file, "");
  EXPECT_NEAR(now.snake.physics.time_step, 1.0 / 120.0, 1e-15);
  EXPECT_TRUE(now.snake.physics.momentum_correction);
  EXPECT_DOUBLE_EQ(now.snake.body.motor_position_gain, 1.0);
  EXPECT_DOUBLE_EQ(now.gaits.gaits[1].yaw.offset, 0.22);
  EXPECT_DOUBLE_EQ(now.gaits.gaits[2].yaw.offset, -0.22);

  RunSources sources = shipped();
  sources.model = "box_240hz";
  const RunConfig previous = loadRunConfig(sources);
  EXPECT_EQ(previous.model_file, kConfigDir + "/models/box_240hz.yaml");
  EXPECT_NEAR(previous.snake.physics.time_step, 1.0 / 240.0, 1e-15);
  EXPECT_FALSE(previous.snake.physics.momentum_correction);
  EXPECT_DOUBLE_EQ(previous.snake.body.motor_position_gain, 0.5);
  EXPECT_DOUBLE_EQ(previous.gaits.gaits[1].yaw.offset, 0.25);
  EXPECT_DOUBLE_EQ(previous.gaits.gaits[2].yaw.offset, -0.25);
  // Everything the model does not name comes from the base files.
  EXPECT_DOUBLE_EQ(previous.gaits.gaits[1].yaw.amplitude, 0.6);
  EXPECT_DOUBLE_EQ(previous.gaits.gaits[0].pitch.amplitude, 0.9);
  EXPECT_EQ(previous.snake.physics.solver_iterations, now.snake.physics.solver_iterations);
  EXPECT_DOUBLE_EQ(previous.snake.body.motor_torque_limit, now.snake.body.motor_torque_limit);
  EXPECT_EQ(previous.effective()["model_file"].as<std::string>(), previous.model_file);

  // The default model's file changes nothing; an override file still goes over the model.
  sources.model = "box_120hz";
  EXPECT_DOUBLE_EQ(loadRunConfig(sources).gaits.gaits[1].yaw.offset, 0.22);
  sources.model = kConfigDir + "/models/box_240hz.yaml";
  sources.override_files = { file("over.yaml", "snake: {physics: {time_step: 0.002}}\n") };
  const RunConfig overridden = loadRunConfig(sources);
  EXPECT_DOUBLE_EQ(overridden.snake.physics.time_step, 0.002);
  EXPECT_DOUBLE_EQ(overridden.snake.body.motor_position_gain, 0.5);
}

TEST_F(RunConfigTest, AnUnknownOrBadModelIsAnErrorSayingWhatIsExpected)
{
  RunSources sources = shipped();
  sources.model = "box_240";
  std::string e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "unknown model 'box_240'");
  expectContains(e, "box_120hz, box_120hz_kp05, box_240hz");
  sources.model = (dir_ / "missing.yaml").string();
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "missing.yaml' does not exist");
  // A model holds the physics (snake, gaits), not the task or the training.
  sources.model = file("model.yaml", "snake: {physics: {solver_iterations: 10}}\ntask: {goal_radius: 2.0}\n");
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "model.yaml (a physics model: sections snake and gaits)");
  expectContains(e, "unknown key 'task'");
  sources.model = file("bad.yaml", "snake: {physics: {time_step: -1}}\n");
  e = errorOf([&] { loadRunConfig(sources); });
  expectContains(e, "bad.yaml");
  expectContains(e, "time_step");
  sources.model = "box_24";
  sources.model_context = "rosparam /train_node: key 'model'";
  expectContains(errorOf([&] { loadRunConfig(sources); }), "rosparam /train_node: key 'model': unknown model");
}

TEST_F(RunConfigTest, ABaseFileCanBeReplacedAndNoTerrainSelected)
{
  RunSources sources = shipped();
  sources.files["snake.yaml"] = file("snake.yaml", "body: {link_count: 5}\n");
  sources.terrain = "";
  const RunConfig run = loadRunConfig(sources);
  EXPECT_EQ(run.snake.body.link_count, 5);
  EXPECT_EQ(run.snake.physics.solver_iterations, SnakeConfig().physics.solver_iterations);  // struct default
  EXPECT_EQ(run.terrain_name, "");
  EXPECT_FALSE(run.effective()["terrain_definition"]);
}

TEST_F(RunConfigTest, TheValuesInEffectReadBackAsTheSameRun)
{
  RunSources sources = shipped();
  sources.overrides = YAML::Load("{agent: {learning_rate: 0.001}, gaits: {action_duration: 0.5}}");
  sources.overrides_source = "rosparam /node";
  const RunConfig run = loadRunConfig(sources);
  const YAML::Node effective = run.effective();
  expectContains(run.describe(), "learning_rate: 0.001");
  expectContains(run.describe(), "terrain: mud");
  // Every section as emitted is a complete config of its own: written as files, it loads the same run.
  const std::string dir = (dir_ / "effective").string();
  std::filesystem::create_directories(dir);
  for (const char* name : { "snake", "gaits", "task" })
  {
    YAML::Emitter out;
    out << effective[name];
    std::ofstream(dir + "/" + name + ".yaml") << out.c_str();
  }
  std::ofstream(dir + "/ddqn.yaml") << ddqnConfigToYaml(run.agent, run.training);
  std::filesystem::copy_file(kConfigDir + "/terrains.yaml", dir + "/terrains.yaml");
  RunSources again;
  again.config_dir = dir;
  const RunConfig reread = loadRunConfig(again);
  EXPECT_EQ(reread.describe().substr(reread.describe().find("snake:")),
            run.describe().substr(run.describe().find("snake:")));
  EXPECT_DOUBLE_EQ(reread.gaits.action_duration, 0.5);
  EXPECT_DOUBLE_EQ(reread.agent.learning_rate, 0.001);
}

}  // namespace
}  // namespace snake_ddqn
