// Benchmark of the camera's renderer, per frame: mid-episode views of the obstacle task on mud (random
// obstacles, moving ones among them, the plant at the goal). The renderers it was chosen against (Bullet's ray
// test per pixel) were timed on the same views at d56858b (bench/README.md).
//
//   bench_camera --config DIR [--episodes E] [--frames F] [--width W --height H]
// Each of E episodes (seeds 1..E) takes 10 actions; after each, F frames of that view are rendered. Prints RESULT
// lines (bench_common.h): the median wall and CPU time of a frame over the views [ms], and the frames rendered.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_common.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  std::string config_dir;
  int episodes = 3, frames = 20, width = 160, height = 120;
  CommandLine cli("bench_camera", "  Prints RESULT lines; exit status: 0 done, 2 bad arguments, 1 any other error");
  cli.text("--config", config_dir, "config directory", true, "DIR")
      .integer("--episodes", episodes, 1, 1000, "episodes (seeds 1..E)")
      .integer("--frames", frames, 1, 100000, "frames rendered of each view")
      .integer("--width", width, 8, 4096, "image columns")
      .integer("--height", height, 8, 4096, "image rows");
  cli.parse(argc, argv);
  RunSources sources;
  sources.config_dir = config_dir;
  sources.terrain = "mud";
  sources.override_files = { config_dir + "/tasks/obstacles.yaml" };
  sources.overrides = YAML::Load("{camera: {enabled: true, width: " + std::to_string(width) +
                                 ", height: " + std::to_string(height) + "}}");
  sources.overrides_source = "bench_camera";
  const RunConfig run = loadRunConfig(sources);
  const std::unique_ptr<SnakeTask> task = makeTask(run);
  std::vector<double> per_frame_ms, per_frame_cpu_ms;
  CameraFrame frame;
  long long rendered = 0;
  for (int e = 1; e <= episodes; ++e)
  {
    task->reset(static_cast<std::uint64_t>(e));
    for (int a = 0; a < 10; ++a)
    {
      const StepResult r = task->step(a % 3);
      if (r.failed)
        break;
      const SnakeWorld& world = task->simulator().world();
      const double w0 = bench::wallSeconds();
      const double c0 = bench::threadCpuSeconds();
      for (int f = 0; f < frames; ++f)
        world.renderCamera(run.camera, frame);
      per_frame_cpu_ms.push_back(1e3 * (bench::threadCpuSeconds() - c0) / frames);
      per_frame_ms.push_back(1e3 * (bench::wallSeconds() - w0) / frames);
      rendered += frames;
      if (r.terminated)
        break;
    }
  }
  bench::printResult("camera_frame_ms", bench::median(per_frame_ms), "ms");
  bench::printResult("camera_frame_cpu_ms", bench::median(per_frame_cpu_ms), "ms");
  bench::printResult("camera_frames", static_cast<double>(rendered), "frames");
  return kExitSuccess;
}
