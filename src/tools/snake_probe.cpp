// snake_probe: runs one gait for N actions on one terrain and prints the head's track as JSON lines.
// ROS-free, so `rosrun snake_ddqn snake_probe ...` needs no master.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/sim/snake_simulator.h"
#include "package_config_dir.h"

namespace
{
struct ProbeArgs
{
  snake_ddqn::RunSources run;
  std::string gait;
  long long actions = -1;
  long long seed = -1;  ///< -1: none
};

ProbeArgs parseArgs(int argc, char** argv)
{
  ProbeArgs args;
  args.run.config_dir = snake_ddqn::packageConfigDir(SNAKE_DDQN_CONFIG_DIR);
  std::string snake_file, gaits_file;
  snake_ddqn::CommandLine cli(
      "snake_probe",
      "  gaits: rectilinear, left_serpentine, right_serpentine\n"
      "  --seed S draws the start heading from S (without it the snake starts at the origin heading +x)\n"
      "  exit status: 0 done, 2 bad arguments or configuration (one message on stderr naming the file, key,\n"
      "  value and what was expected), 1 the physics blew up or any other error");
  cli.text("--terrain", args.run.terrain, "terrain name in the terrains file", true, "NAME")
      .text("--gait", args.gait, "gait to run", true, "NAME")
      .integer("--actions", args.actions, 0, std::numeric_limits<long long>::max(), "actions to run", true)
      .integer("--seed", args.seed, 0, std::numeric_limits<long long>::max(), "seed of the start heading")
      .text("--model", args.run.model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .text("--terrains", args.run.terrains_file, "terrains file (default config/terrains.yaml)", false, "FILE")
      .text("--snake", snake_file, "snake file (default config/snake.yaml)", false, "FILE")
      .text("--gaits", gaits_file, "gaits file (default config/gaits.yaml)", false, "FILE");
  cli.parse(argc, argv);
  if (!snake_file.empty())
    args.run.files["snake.yaml"] = snake_file;
  if (!gaits_file.empty())
    args.run.files["gaits.yaml"] = gaits_file;
  return args;
}

void printJsonLine(const std::string& body)
{
  std::printf("{%s}\n", body.c_str());
}
}  // namespace

int main(int argc, char** argv)
{
  using snake_ddqn::ConfigError;
  const ProbeArgs args = parseArgs(argc, argv);
  try
  {
    const snake_ddqn::Gait gait = snake_ddqn::gaitFromName(args.gait);
    const snake_ddqn::RunConfig run = snake_ddqn::loadRunConfig(args.run);
    const snake_ddqn::TerrainConfig& terrain = run.terrain;
    const snake_ddqn::SnakeConfig& snake = run.snake;
    const snake_ddqn::GaitConfig& gaits = run.gaits;

    double start_yaw = 0.0;  // [rad]
    if (args.seed >= 0)
    {
      std::mt19937_64 rng(static_cast<unsigned long long>(args.seed));
      start_yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    }
    snake_ddqn::SnakeSimulator simulator(snake, gaits, terrain);
    simulator.reset(0.0, 0.0, start_yaw);
    const double x0 = simulator.world().headX();
    const double y0 = simulator.world().headY();

    // Unwrapped heading change, accumulated every physics step so that no turn is lost to wrapping.
    double yaw_change = 0.0;  // [rad]
    double last_yaw = simulator.world().headYaw();
    const auto track_yaw = [&](const snake_ddqn::SnakeWorld& world) {
      const double yaw = world.headYaw();
      yaw_change += std::remainder(yaw - last_yaw, 2.0 * M_PI);
      last_yaw = yaw;
    };

    const auto wall_start = std::chrono::steady_clock::now();
    bool blown_up = false;
    char line[256];
    for (long long k = 0; k < args.actions && !blown_up; ++k)
    {
      blown_up = !simulator.executeAction(gait, track_yaw);
      const auto& world = simulator.world();
      std::snprintf(line, sizeof(line), "\"action\":%lld,\"t\":%.4f,\"x\":%.5f,\"y\":%.5f,\"yaw_deg\":%.3f", k,
                    world.time(), world.headX(), world.headY(), world.headYaw() * 180.0 / M_PI);
      printJsonLine(line);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const auto& world = simulator.world();
    const double distance = std::hypot(world.headX() - x0, world.headY() - y0);
    const double sim_time = world.time();
    std::snprintf(line, sizeof(line),
                  "\"summary\":true,\"terrain\":\"%s\",\"gait\":\"%s\",\"actions\":%lld,\"sim_time\":%.4f,"
                  "\"distance\":%.5f,\"speed\":%.5f,\"yaw_change_deg\":%.3f,\"turn_rate_deg_s\":%.4f,"
                  "\"real_time_factor\":%.2f,\"blown_up\":%s",
                  terrain.name.c_str(), args.gait.c_str(), args.actions, sim_time, distance,
                  sim_time > 0 ? distance / sim_time : 0.0, yaw_change * 180.0 / M_PI,
                  sim_time > 0 ? yaw_change * 180.0 / M_PI / sim_time : 0.0, wall > 0 ? sim_time / wall : 0.0,
                  blown_up ? "true" : "false");
    printJsonLine(line);
    if (blown_up)
    {
      std::cerr << "snake_probe: the physics blew up (NaN or absurd velocity) at t = " << sim_time << " s"
                << std::endl;
      return snake_ddqn::kExitRuntimeFailure;
    }
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_probe: " << e.what() << std::endl;
    return snake_ddqn::kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_probe: error: " << e.what() << std::endl;
    return snake_ddqn::kExitRuntimeFailure;
  }
  return snake_ddqn::kExitSuccess;
}
