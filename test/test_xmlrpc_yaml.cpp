// rosparam values (XmlRpc) become YAML that the core's validated fromYaml path reads, and the nodes'
// parameters are read from it; no ROS master needed.
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/xmlrpc_yaml.h"

#include "config_test_util.h"

using snake_ddqn::ConfigError;
using snake_ddqn::ConfigReader;
using snake_ddqn::xmlRpcToYaml;
using XmlRpc::XmlRpcValue;

namespace
{
using snake_ddqn::test::errorOf;
using snake_ddqn::test::expectContains;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

snake_ddqn::NodeDefaults defaults()
{
  snake_ddqn::NodeDefaults d;
  d.config_dir = kConfigDir;
  d.default_checkpoint = "/nonexistent/snake_ddqn/models/best.pt";
  return d;
}

/// A fresh empty directory under /tmp, removed at the end of the test.
struct TempDir
{
  TempDir()
  {
    path = std::filesystem::temp_directory_path() /
           ("snake_ddqn_test_xmlrpc_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
  static int counter;
};
int TempDir::counter = 0;
}  // namespace

// ---- XmlRpc -> YAML ---------------------------------------------------------------------------------------

TEST(XmlRpcToYaml, IntStaysAnIntegerAndIsAlsoAcceptedAsADouble)
{
  XmlRpcValue ns;
  ns["n"] = 3;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  EXPECT_EQ(yaml["n"].Scalar(), "3");
  ConfigReader reader(yaml, "test");
  EXPECT_EQ(reader.getInt("n", 0, 0, 10), 3);
  ConfigReader reader2(yaml, "test");
  EXPECT_DOUBLE_EQ(reader2.getDouble("n", 0.0, 0.0, 10.0), 3.0);
}

TEST(XmlRpcToYaml, DoubleStaysADoubleSoAnIntegerKeyRejectsIt)
{
  XmlRpcValue ns;
  ns["x"] = 3.0;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  EXPECT_EQ(yaml["x"].Scalar(), "3.0");
  ConfigReader as_double(yaml, "test");
  EXPECT_DOUBLE_EQ(as_double.getDouble("x", 0.0, 0.0, 10.0), 3.0);
  ConfigReader as_int(yaml, "test");
  EXPECT_THROW(as_int.getInt("x", 0, 0, 10), ConfigError);
}

TEST(XmlRpcToYaml, DoublesReadBackExactly)
{
  for (double value : { 0.1, 0.00025, 1e-7, -2.5, 123456.789, 1.0 / 3.0, 4.166666666666667e-3 })
  {
    const std::string text = snake_ddqn::doubleToYamlText(value);
    EXPECT_NE(text.find_first_of(".e"), std::string::npos) << text;
    EXPECT_EQ(std::stod(text), value) << text;
  }
  EXPECT_EQ(snake_ddqn::doubleToYamlText(0.1), "0.1");
  EXPECT_EQ(snake_ddqn::doubleToYamlText(-0.0), "-0.0");
}

TEST(XmlRpcToYaml, AnIntegralDoubleBeyondTheXmlRpcIntRangeIsAnInteger)
{
  XmlRpcValue ns;
  ns["seed"] = 4294967296.0;  // 2^32: rosparam cannot hold it as an int
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  EXPECT_EQ(yaml["seed"].Scalar(), "4294967296");
  ConfigReader reader(yaml, "test");
  EXPECT_EQ(reader.getInt64("seed", 0, 0, 1LL << 40), 1LL << 32);
}

TEST(XmlRpcToYaml, Bools)
{
  XmlRpcValue ns;
  ns["yes"] = true;
  ns["no"] = false;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  ConfigReader reader(yaml, "test");
  EXPECT_TRUE(reader.getBool("yes", false));
  EXPECT_FALSE(reader.getBool("no", true));
  ConfigReader as_int(yaml, "test");
  EXPECT_THROW(as_int.getInt("yes", 0, 0, 1), ConfigError);
}

TEST(XmlRpcToYaml, StringsIncludingPyYamlsExponentWithoutDot)
{
  XmlRpcValue ns;
  ns["terrain"] = std::string("mud");
  // PyYAML (rosparam) reads 1e-7 without a dot as the string "1e-7": it must still read as a number.
  ns["tiny"] = std::string("1e-7");
  ns["empty"] = std::string("");
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  ConfigReader reader(yaml, "test");
  EXPECT_EQ(reader.getString("terrain", ""), "mud");
  EXPECT_DOUBLE_EQ(reader.getDouble("tiny", 0.0, 0.0, 1.0), 1e-7);
  EXPECT_EQ(reader.getString("empty", "x"), "");
}

TEST(XmlRpcToYaml, ListsOfMixedValues)
{
  XmlRpcValue ns;
  XmlRpcValue list;
  list.setSize(3);
  list[0] = 1;
  list[1] = 2.5;
  list[2] = std::string("three");
  ns["list"] = list;
  XmlRpcValue numbers;
  numbers.setSize(2);
  numbers[0] = 1;
  numbers[1] = 0.5;
  ns["numbers"] = numbers;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  ASSERT_TRUE(yaml["list"].IsSequence());
  ASSERT_EQ(yaml["list"].size(), 3u);
  EXPECT_EQ(yaml["list"][0].Scalar(), "1");
  EXPECT_EQ(yaml["list"][1].Scalar(), "2.5");
  EXPECT_EQ(yaml["list"][2].Scalar(), "three");
  ConfigReader reader(yaml, "test");
  EXPECT_EQ(reader.getDoubleList("numbers", {}, 0.0, 10.0, 2), (std::vector<double>{ 1.0, 0.5 }));
  ConfigReader reader2(yaml, "test");
  EXPECT_THROW(reader2.getDoubleList("list", {}, 0.0, 10.0), ConfigError);
}

TEST(XmlRpcToYaml, NestedStructsReachTheCoresFromYaml)
{
  XmlRpcValue ns;
  ns["agent"]["gamma"] = 0.95;
  ns["agent"]["batch_size"] = 32;
  ns["agent"]["min_replay_size"] = 100;
  ns["agent"]["network"]["hidden_units"] = 16;
  ns["agent"]["target"] = std::string("dqn");
  ns["training"]["episodes"] = 7;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  ASSERT_TRUE(yaml["agent"]["network"].IsMap());
  snake_ddqn::AgentConfig agent;
  snake_ddqn::TrainingConfig training;
  snake_ddqn::ddqnConfigFromYaml(yaml, "rosparam /node", agent, training);
  EXPECT_DOUBLE_EQ(agent.gamma, 0.95);
  EXPECT_EQ(agent.batch_size, 32);
  EXPECT_EQ(agent.network.hidden_units, 16);
  EXPECT_EQ(agent.target, snake_ddqn::TargetType::DQN);
  EXPECT_EQ(training.episodes, 7);
}

TEST(XmlRpcToYaml, AWrongTypeDeepInsideIsReportedByTheCoreWithItsKey)
{
  XmlRpcValue ns;
  ns["agent"]["batch_size"] = 3.5;
  const YAML::Node yaml = xmlRpcToYaml(ns, "/node");
  snake_ddqn::AgentConfig agent;
  snake_ddqn::TrainingConfig training;
  const std::string error =
      errorOf([&] { snake_ddqn::ddqnConfigFromYaml(yaml, "rosparam /node", agent, training); });
  expectContains(error, "batch_size");
  expectContains(error, "3.5");
}

TEST(XmlRpcToYaml, InvalidIsNullAndDateTimeIsAnErrorNamingThePath)
{
  EXPECT_TRUE(xmlRpcToYaml(XmlRpcValue(), "/node").IsNull());
  std::tm when{};
  when.tm_year = 121;
  XmlRpcValue ns;
  ns["when"] = XmlRpcValue(&when);
  expectContains(errorOf([&] { xmlRpcToYaml(ns, "/node"); }), "/node/when");
}

// ---- mergeYaml ------------------------------------------------------------------------------------------------

TEST(MergeYaml, MappingsMergeKeyByKeyAndOtherValuesReplace)
{
  const YAML::Node base = YAML::Load("{a: 1, b: {c: 2, d: [1, 2]}, e: x}");
  const YAML::Node over = YAML::Load("{b: {c: 3, d: [9]}, f: 4}");
  const YAML::Node merged = snake_ddqn::mergeYaml(base, over);
  EXPECT_EQ(merged["a"].as<int>(), 1);
  EXPECT_EQ(merged["b"]["c"].as<int>(), 3);
  ASSERT_EQ(merged["b"]["d"].size(), 1u);
  EXPECT_EQ(merged["b"]["d"][0].as<int>(), 9);
  EXPECT_EQ(merged["e"].as<std::string>(), "x");
  EXPECT_EQ(merged["f"].as<int>(), 4);
  // Inputs unchanged.
  EXPECT_EQ(base["b"]["c"].as<int>(), 2);
  EXPECT_FALSE(base["f"]);
  EXPECT_EQ(snake_ddqn::mergeYaml(base, YAML::Node())["a"].as<int>(), 1);
}

// ---- train_node parameters ------------------------------------------------------------------------------------

TEST(TrainNodeParams, AnEmptyNamespaceGivesTheShippedConfigAndTheDocumentedDefaults)
{
  const auto p = snake_ddqn::trainNodeParamsFromYaml(YAML::Node(), "/train_node", defaults());
  EXPECT_EQ(p.terrain_name, "mud");
  EXPECT_EQ(p.terrain.name, "mud");
  EXPECT_DOUBLE_EQ(p.publish_rate, 10.0);
  EXPECT_DOUBLE_EQ(p.real_time_factor, 0.0);
  EXPECT_FALSE(p.resume);
  EXPECT_EQ(p.world_frame, "odom");  // REP 105
  EXPECT_EQ(p.base_frame, "base_link");
  EXPECT_FALSE(p.publish_clock);
  EXPECT_EQ(p.training.episodes, 662);
  EXPECT_EQ(p.agent.batch_size, 64);
  EXPECT_EQ(p.snake.body.link_count, 11);
  EXPECT_EQ(p.gaits.gaits.size(), 3u);
  EXPECT_DOUBLE_EQ(p.task.goal_radius, 1.0);
  // ~output_dir absent: training.output_dir of ddqn.yaml, made absolute, and the trainer gets the same.
  EXPECT_TRUE(std::filesystem::path(p.output_dir).is_absolute());
  EXPECT_EQ(std::filesystem::path(p.output_dir).filename(), "train");
  EXPECT_EQ(p.training.output_dir, p.output_dir);
  expectContains(p.describe(), "terrain: mud");
  expectContains(p.describe(), "batch_size: 64");
}

TEST(TrainNodeParams, RosparamValuesOverrideTheShippedFilesKeyByKey)
{
  TempDir dir;
  XmlRpcValue ns;
  ns["terrain"] = std::string("wooden");
  ns["publish_rate"] = 5;  // an int where a double is expected
  ns["real_time_factor"] = 1.0;
  ns["output_dir"] = dir.path.string();
  ns["snake"]["physics"]["solver_iterations"] = 20;
  ns["gaits"]["action_duration"] = 0.5;
  ns["task"]["goal_radius"] = 0.5;
  ns["agent"]["learning_rate"] = 0.001;
  ns["training"]["episodes"] = 3;
  const auto p = snake_ddqn::trainNodeParamsFromYaml(xmlRpcToYaml(ns, "/train_node"), "/train_node", defaults());
  EXPECT_EQ(p.terrain.name, "wooden");
  EXPECT_DOUBLE_EQ(p.publish_rate, 5.0);
  EXPECT_DOUBLE_EQ(p.real_time_factor, 1.0);
  EXPECT_EQ(p.output_dir, dir.path.string());
  EXPECT_EQ(p.training.output_dir, dir.path.string());
  EXPECT_EQ(p.snake.physics.solver_iterations, 20);
  EXPECT_NEAR(p.snake.physics.time_step, 1.0 / 120.0, 1e-12);  // the rest of snake.yaml still applies
  EXPECT_EQ(p.snake.body.link_count, 11);
  EXPECT_DOUBLE_EQ(p.gaits.action_duration, 0.5);
  EXPECT_EQ(p.gaits.gaits.size(), 3u);
  EXPECT_DOUBLE_EQ(p.task.goal_radius, 0.5);
  EXPECT_DOUBLE_EQ(p.task.arena_length, 6.0);
  EXPECT_DOUBLE_EQ(p.agent.learning_rate, 0.001);
  EXPECT_DOUBLE_EQ(p.agent.gamma, 0.98);
  EXPECT_EQ(p.training.episodes, 3);
  EXPECT_EQ(p.training.max_episode_steps, 100);
}

TEST(TrainNodeParams, BadParametersAreErrorsNamingTheParameter)
{
  const auto error = [](const std::string& yaml_text) {
    return errorOf([&] {
      snake_ddqn::trainNodeParamsFromYaml(YAML::Load(yaml_text), "/train_node", defaults());
    });
  };
  // Out of range.
  std::string e = error("{publish_rate: -1.0}");
  expectContains(e, "/train_node");
  expectContains(e, "publish_rate");
  expectContains(e, "-1");
  // Wrong type.
  expectContains(error("{real_time_factor: fast}"), "real_time_factor");
  expectContains(error("{resume: 3}"), "resume");
  expectContains(error("{training: {episodes: 2.5}}"), "episodes");
  expectContains(error("{snake: 3}"), "snake");
  expectContains(error("{publish_clock: maybe}"), "publish_clock");
  // Frames tf2 would refuse, or one frame for both.
  expectContains(error("{world_frame: ''}"), "world_frame");
  expectContains(error("{base_frame: /base_link}"), "no leading '/'");
  expectContains(error("{world_frame: mud/odom, base_frame: mud/odom}"), "other than ~world_frame");
  // Unknown keys, with a near-miss suggestion.
  e = error("{terain: mud}");
  expectContains(e, "terain");
  expectContains(e, "did you mean 'terrain'");
  expectContains(error("{trainig: {episodes: 3}}"), "did you mean 'training'");
  expectContains(error("{agent: {gama: 0.9}}"), "gama");
  expectContains(error("{snake: {physics: {time_stepp: 0.01}}}"), "time_stepp");
  // An evaluate_node parameter on train_node says where the value belongs.
  e = error("{episodes: 10}");
  expectContains(e, "episodes");
  expectContains(e, "~training/episodes");
  // Unknown terrain: the error names the parameter and lists the known terrains.
  e = error("{terrain: lava}");
  expectContains(e, "terrain");
  expectContains(e, "lava");
  expectContains(e, "wooden");
  // A terrains file that does not exist.
  expectContains(error("{terrains_file: /nonexistent/terrains.yaml}"), "terrains_file");
  // Resume without a checkpoint to resume from.
  TempDir dir;
  e = error("{resume: true, output_dir: " + dir.path.string() + "}");
  expectContains(e, "resume");
  expectContains(e, "latest.pt");
  // Pacing with the overlapped loop would replay an episode whenever a step is redone: a contradiction.
  e = error("{real_time_factor: 1.5, training: {overlap_physics: true}}");
  expectContains(e, "real_time_factor");
  expectContains(e, "1.5");
  expectContains(e, "overlap_physics");
}

TEST(TrainNodeParams, TheSequentialLoopIsTheDefaultAndMayBePaced)
{
  const auto p = snake_ddqn::trainNodeParamsFromYaml(YAML::Load("{real_time_factor: 1.0}"), "/train_node", defaults());
  EXPECT_FALSE(p.training.overlap_physics);
  EXPECT_DOUBLE_EQ(p.real_time_factor, 1.0);
  const auto unpaced = snake_ddqn::trainNodeParamsFromYaml(YAML::Load("{training: {overlap_physics: true}}"),
                                                           "/train_node", defaults());
  EXPECT_TRUE(unpaced.training.overlap_physics);
}

TEST(TrainNodeParams, ResumeFindsLatestInTheOutputDir)
{
  TempDir dir;
  std::ofstream(dir.path / "latest.pt") << "x";
  const auto p = snake_ddqn::trainNodeParamsFromYaml(
      YAML::Load("{resume: true, output_dir: " + dir.path.string() + "}"), "/train_node", defaults());
  EXPECT_TRUE(p.resume);
  EXPECT_EQ(p.resume_checkpoint, (dir.path / "latest.pt").string());
}

TEST(TrainNodeParams, AUsersOwnTerrainsFileWorksByName)
{
  TempDir dir;
  std::ofstream(dir.path / "my_terrains.yaml") << "terrains:\n  ice:\n    friction: 0.05\n";
  const auto p = snake_ddqn::trainNodeParamsFromYaml(
      YAML::Load("{terrain: ice, terrains_file: " + (dir.path / "my_terrains.yaml").string() + "}"), "/train_node",
      defaults());
  EXPECT_EQ(p.terrain.name, "ice");
  EXPECT_DOUBLE_EQ(p.terrain.friction, 0.05);
}

TEST(TrainNodeParams, ThePhysicsModelIsAParameter)
{
  const auto p = snake_ddqn::trainNodeParamsFromYaml(YAML::Load("{model: box_240hz}"), "/train_node", defaults());
  EXPECT_NEAR(p.snake.physics.time_step, 1.0 / 240.0, 1e-15);
  EXPECT_FALSE(p.snake.physics.momentum_correction);
  // The rosparam sections still go over the model.
  const auto q = snake_ddqn::trainNodeParamsFromYaml(
      YAML::Load("{model: box_240hz, snake: {physics: {momentum_correction: true}}}"), "/train_node", defaults());
  EXPECT_TRUE(q.snake.physics.momentum_correction);
  EXPECT_NEAR(q.snake.physics.time_step, 1.0 / 240.0, 1e-15);
  const std::string e = errorOf(
      [&] { snake_ddqn::trainNodeParamsFromYaml(YAML::Load("{model: box_99hz}"), "/train_node", defaults()); });
  expectContains(e, "rosparam /train_node: key 'model': unknown model 'box_99hz'");
  expectContains(e, "box_240hz");
}

// ---- evaluate_node parameters ---------------------------------------------------------------------------------

TEST(EvaluateNodeParams, Defaults)
{
  const auto p =
      snake_ddqn::evaluateNodeParamsFromYaml(YAML::Load("{policy: heuristic}"), "/evaluate_node", defaults());
  EXPECT_EQ(p.episodes, 50);
  EXPECT_EQ(p.seed, 2021u);
  EXPECT_EQ(p.policy, "heuristic");
  EXPECT_DOUBLE_EQ(p.heuristic_threshold, 15.0);
  EXPECT_EQ(p.terrain_name, "mud");
  EXPECT_EQ(p.training.max_episode_steps, 100);
  EXPECT_EQ(std::filesystem::path(p.output_dir).filename(), "eval");
}

TEST(EvaluateNodeParams, ValuesFromRosparam)
{
  TempDir dir;
  std::ofstream(dir.path / "model.pt") << "x";
  XmlRpcValue ns;
  ns["episodes"] = 5;
  ns["seed"] = 7;
  ns["policy"] = std::string("checkpoint");
  ns["checkpoint"] = (dir.path / "model.pt").string();
  ns["terrain"] = std::string("concrete");
  ns["output_dir"] = dir.path.string();
  ns["training"]["max_episode_steps"] = 12;
  const auto p =
      snake_ddqn::evaluateNodeParamsFromYaml(xmlRpcToYaml(ns, "/evaluate_node"), "/evaluate_node", defaults());
  EXPECT_EQ(p.episodes, 5);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.checkpoint, (dir.path / "model.pt").string());
  EXPECT_EQ(p.terrain.name, "concrete");
  EXPECT_EQ(p.training.max_episode_steps, 12);
  expectContains(p.describe(), "episodes: 5");
}

TEST(EvaluateNodeParams, BadParametersAreErrorsNamingTheParameter)
{
  const auto error = [](const std::string& yaml_text) {
    return errorOf([&] {
      snake_ddqn::evaluateNodeParamsFromYaml(YAML::Load(yaml_text), "/evaluate_node", defaults());
    });
  };
  std::string e = error("{policy: checkpoint, checkpoint: /nonexistent/best.pt}");
  expectContains(e, "checkpoint");
  expectContains(e, "/nonexistent/best.pt");
  // The default checkpoint is checked too.
  expectContains(error("{}"), "checkpoint");
  expectContains(error("{policy: heuristic, episodes: 0}"), "episodes");
  expectContains(error("{policy: heuristic, episodes: 2.0}"), "episodes");
  expectContains(error("{policy: heuristic, seed: -1}"), "seed");
  e = error("{policy: heuristc}");
  expectContains(e, "policy");
  expectContains(e, "did you mean 'heuristic'");
  expectContains(error("{policy: heuristic, heuristic_threshold_deg: 200}"), "heuristic_threshold_deg");
  expectContains(error("{policy: heuristic, heuristic_threshold: 15}"), "renamed heuristic_threshold_deg");
  e = error("{policy: heuristic, resume: true}");
  expectContains(e, "resume");
  expectContains(e, "train_node");
}
