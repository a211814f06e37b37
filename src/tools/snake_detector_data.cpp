// Writes a goal detector's data set of frames the simulator renders (detector_scenes.h) in the format of
// detector_dataset.h: a snake on the default terrain, the camera of config/camera.yaml, random scenes of the
// chosen split. --poses rest: the snake at rest, its head level; gait: each frame at the end of 1-3 random
// actions from rest (the head rolled and pitched as the gait leaves it, as the task takes its frames), the scene
// placed around the head where it then is.
//
//   snake_detector_data --config DIR --out DIR --split train|held_out [--frames N] [--seed S] [--poses rest|gait]
// The same seed and split give the same files. Exit status: 0 done, 2 bad arguments or an existing data set, 1
// any other error.
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/rl/perception/detector_scenes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_simulator.h"

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  std::string config_dir, out, split_name, poses = "rest";
  int frames = 1000;
  long long seed = 1;
  CommandLine cli("snake_detector_data",
                  "  Exit status: 0 done, 2 bad arguments or --out holds a data set, 1 any other error");
  cli.text("--config", config_dir, "config directory (camera.yaml, the snake, the default terrain)", true, "DIR")
      .text("--out", out, "the data set's directory (created; must not hold a labels.csv)", true, "DIR")
      .choice("--split", split_name, { "train", "held_out" }, "which grounds, lights and distractors", true)
      .integer("--frames", frames, 1, 1000000, "frames to write")
      .integer("--seed", seed, 0, 1LL << 62, "the scenes' and the noise's random seed")
      .choice("--poses", poses, { "rest", "gait" }, "the snake at rest, or after 1-3 random actions", false);
  cli.parse(argc, argv);
  try
  {
    if (std::filesystem::exists(out + "/labels.csv"))
    {
      std::cerr << "snake_detector_data: " << out << "/labels.csv exists: refusing to overwrite a data set\n";
      return kExitBadInput;
    }
    RunSources sources;
    sources.config_dir = config_dir;
    sources.terrain = "default";
    sources.overrides = YAML::Load("{}");
    sources.overrides_source = "snake_detector_data";
    const RunConfig run = loadRunConfig(sources);
    CameraConfig camera = run.camera;
    camera.enabled = true;
    SnakeSimulator simulator(run.snake, run.gaits, run.terrain);
    SnakeWorld& world = simulator.world();
    const DetectorSplit split = detectorSplitFromName(split_name);
    createDetectorDataset(out, camera);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    CameraFrame frame;
    int visible = 0;
    for (int i = 0; i < frames; ++i)
    {
      const DetectorScene scene = randomDetectorScene(split, camera, rng);
      DetectorLabel label;
      if (poses == "rest")
        label = renderDetectorScene(world, camera, scene, rng, frame);
      else
      {
        simulator.reset(0.0, 0.0, 0.0);
        const int actions = 1 + static_cast<int>(uniformIndex(rng, 3));
        for (int a = 0; a < actions; ++a)
          if (!simulator.executeAction(static_cast<Gait>(uniformIndex(rng, kGaitCount))))
            throw std::runtime_error("the physics blew up in frame " + std::to_string(i) + "'s gait");
        label = renderDetectorSceneAsPosed(
            world, camera, sceneAtHeadPose(scene, world.headX(), world.headY(), world.headYaw()), rng, frame);
      }
      char name[32];
      std::snprintf(name, sizeof(name), "%06d", i);
      label.image = std::string("images/") + name + ".ppm";
      label.depth = std::string("depth/") + name + ".pgm";
      appendDetectorSample(out, label, frame);
      visible += label.visible ? 1 : 0;
    }
    std::cout << "snake_detector_data: " << frames << " frames (" << visible << " with the goal in view) of split "
              << split_name << ", seed " << seed << " in " << out << "\n";
    return kExitSuccess;
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_detector_data: " << e.what() << "\n";
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_detector_data: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
}
