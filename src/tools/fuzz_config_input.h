// One input of the config fuzzer: YAML text through every config loader of the core. Shared by the libFuzzer
// harness (fuzz_config.cpp) and the gtest that replays test/fuzz_corpus/, so that a crash found once stays a
// regression test.
#ifndef SNAKE_DDQN_TOOLS_FUZZ_CONFIG_INPUT_H
#define SNAKE_DDQN_TOOLS_FUZZ_CONFIG_INPUT_H

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// Feeds `text` to parseYamlText and, if it parses, to every loader (snake, gaits, task, agent/training,
/// terrains), a merge over itself and the emitters (each config's values in effect must read back equal). A config or a ConfigError is the only acceptable outcome:
/// anything else thrown (a yaml-cpp exception, std::out_of_range...) leaves this function, and a crash, a
/// hang or a sanitizer report is a bug. A ddqn config that loads must read back equal from ddqnConfigToYaml
/// (std::logic_error otherwise).
inline void fuzzConfigText(const std::string& text)
{
  YAML::Node root;
  try
  {
    root = parseYamlText(text, "fuzz.yaml");
  }
  catch (const ConfigError&)
  {
    return;
  }
  const auto attempt = [](auto load) {
    try
    {
      load();
    }
    catch (const ConfigError&)
    {
    }
  };
  // What loads must read back the same from its values in effect (the field tables' emitters).
  const auto roundTrip = [](const YAML::Node& emitted, const auto& read_back, const auto& emit) {
    YAML::Emitter first;
    first << emitted;
    YAML::Emitter again;
    again << emit(read_back(parseYamlText(first.c_str(), "round trip")));
    if (std::string(first.c_str()) != again.c_str())
      throw std::logic_error(std::string("the values in effect do not read back equal:\n") + first.c_str());
  };
  attempt([&] {
    roundTrip(snakeConfigToYaml(snakeConfigFromYaml(root, "fuzz.yaml")),
              [](const YAML::Node& n) { return snakeConfigFromYaml(n, "round trip"); }, snakeConfigToYaml);
  });
  attempt([&] {
    roundTrip(gaitConfigToYaml(gaitConfigFromYaml(root, "fuzz.yaml")),
              [](const YAML::Node& n) { return gaitConfigFromYaml(n, "round trip"); }, gaitConfigToYaml);
  });
  attempt([&] {
    roundTrip(taskConfigToYaml(taskConfigFromYaml(root, "fuzz.yaml")),
              [](const YAML::Node& n) { return taskConfigFromYaml(n, "round trip"); }, taskConfigToYaml);
  });
  attempt([&] { TerrainLibrary::fromYaml(root, "fuzz.yaml"); });
  // Obstacle layouts: read back equal, checked against the task's arena and drawn once.
  attempt([&] {
    const ObstacleLayoutLibrary layouts = ObstacleLayoutLibrary::fromYaml(root, "fuzz.yaml");
    for (const std::string& name : layouts.names())
    {
      YAML::Node entry(YAML::NodeType::Map);
      entry["layouts"]["again"] = obstacleLayoutToYaml(layouts.get(name));
      roundTrip(entry, [](const YAML::Node& n) { return ObstacleLayoutLibrary::fromYaml(n, "round trip"); },
                [](const ObstacleLayoutLibrary& again) {
                  YAML::Node node(YAML::NodeType::Map);
                  node["layouts"]["again"] = obstacleLayoutToYaml(again.get("again"));
                  return node;
                });
      checkLayout(layouts.get(name), ArenaBox{}, 1.1, ReachabilityGrid{});
      drawLayout(layouts.get(name), ArenaBox{}, { -1.8, 0.0, 0.0 }, { 2.2, 0.0 }, 1.1, 1);
    }
  });
  attempt([&] {
    AgentConfig agent;
    TrainingConfig training;
    ddqnConfigFromYaml(root, "fuzz.yaml", agent, training);
    AgentConfig agent2;
    TrainingConfig training2;
    const std::string again = ddqnConfigToYaml(agent, training);
    ddqnConfigFromYaml(parseYamlText(again, "round trip"), "round trip", agent2, training2);
    if (ddqnConfigToYaml(agent2, training2) != again)
      throw std::logic_error("ddqnConfigToYaml does not read back equal:\n" + again);
  });
  attempt([&] { agentConfigFromYaml(root, "fuzz.yaml"); });
  attempt([&] { trainingConfigFromYaml(root, "fuzz.yaml"); });
  // What the nodes do with a namespace: merge it over a file, log it.
  const YAML::Node merged = mergeYaml(root, root);
  YAML::Emitter out;
  out << merged;
}

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TOOLS_FUZZ_CONFIG_INPUT_H
