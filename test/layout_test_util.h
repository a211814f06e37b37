// The obstacle layouts' tests' common ground: the shipped layouts file, the task's arena and the paper's snake,
// and a library read from YAML text (its errors name "test.yaml").
#ifndef SNAKE_DDQN_TEST_LAYOUT_TEST_UTIL_H
#define SNAKE_DDQN_TEST_LAYOUT_TEST_UTIL_H

#include <string>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

namespace snake_ddqn
{
namespace test
{
const std::string kShippedLayoutsFile = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/obstacles.yaml";
const ArenaBox kTaskArena{ 3.0, 2.0 };  // config/task.yaml: 6 x 4 m
constexpr double kSnakeBody = 1.1;      // the paper's snake [m]

inline ObstacleLayoutLibrary libraryOf(const std::string& text)
{
  return ObstacleLayoutLibrary::fromYaml(parseYamlText(text, "test.yaml"), "test.yaml");
}
}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_LAYOUT_TEST_UTIL_H
