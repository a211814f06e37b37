// Scenes for the camera and goal detector tests: the world on the default terrain with the snake's head at the
// origin heading +x, the camera switched on (camera.yaml's defaults otherwise), boxes of a chosen height.
#ifndef SNAKE_DDQN_TEST_CAMERA_TEST_UTIL_H
#define SNAKE_DDQN_TEST_CAMERA_TEST_UTIL_H

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>

#include "obstacle_test_util.h"
#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/snake_world.h"

namespace snake_ddqn
{
namespace test
{
/// The package's run on the default terrain.
inline RunConfig defaultTerrainRun()
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.terrain = "default";
  sources.overrides = YAML::Load("{}");
  sources.overrides_source = "test";
  return loadRunConfig(sources);
}

/// The package's run on the default terrain, its world reset at (0, 0) heading 0.
inline std::unique_ptr<SnakeWorld> worldAtOrigin()
{
  const RunConfig run = defaultTerrainRun();
  auto world = std::make_unique<SnakeWorld>(run.snake, run.terrain);
  world->reset(0.0, 0.0, 0.0);
  return world;
}

/// camera.yaml's defaults, enabled.
inline CameraConfig cameraOn()
{
  CameraConfig camera;
  camera.enabled = true;
  return camera;
}

/// A fresh, empty detector data set in `dir` (whatever was there removed) of camera.yaml's camera, enabled, at
/// width x height px.
inline void createEmptyDetectorDataset(const std::string& dir, int width, int height)
{
  std::filesystem::remove_all(dir);
  CameraConfig camera = cameraOn();
  camera.width = width;
  camera.height = height;
  createDetectorDataset(dir, camera);
}

/// A static box centred at (x, y) [m], `length` along x, `width` along y, `height` high [m].
inline Obstacle boxOfHeight(double x, double y, double length, double width, double height)
{
  Obstacle o = box(x, y, length, width);
  o.height = height;
  return o;
}
}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_CAMERA_TEST_UTIL_H
