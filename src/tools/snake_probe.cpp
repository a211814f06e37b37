// snake_probe: runs one gait for N actions on one terrain and prints the head's track as JSON lines.
// ROS-free, so `rosrun snake_ddqn snake_probe ...` needs no master.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/sim/snake_simulator.h"
#include "snake_ddqn/sim/terrain.h"

namespace
{
const char* const kUsage =
    "usage: snake_probe --terrain NAME --gait NAME --actions N [--seed S] [--terrains FILE]\n"
    "                   [--snake FILE] [--gaits FILE]\n"
    "  gaits: rectilinear, left_serpentine, right_serpentine\n"
    "  --seed S draws the start heading from S (without it the snake starts at the origin heading +x)\n"
    "  exit status: 0 done, 2 bad arguments or configuration (one message on stderr naming the file, key,\n"
    "  value and what was expected), 3 the physics blew up, 1 any other error";

struct ProbeArgs
{
  std::string terrain;
  std::string gait;
  long long actions = -1;
  bool has_seed = false;
  unsigned long long seed = 0;
  std::string terrains_file = std::string(SNAKE_DDQN_CONFIG_DIR) + "/terrains.yaml";
  std::string snake_file = std::string(SNAKE_DDQN_CONFIG_DIR) + "/snake.yaml";
  std::string gaits_file = std::string(SNAKE_DDQN_CONFIG_DIR) + "/gaits.yaml";
};

[[noreturn]] void usageError(const std::string& message)
{
  std::cerr << "snake_probe: " << message << "\n" << kUsage << std::endl;
  std::exit(2);
}

long long parseCount(const std::string& flag, const std::string& text, long long min_value)
{
  std::size_t used = 0;
  long long value = 0;
  try
  {
    value = std::stoll(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used != text.size() || text.empty() || value < min_value)
    usageError(flag + " '" + text + "': expected an integer >= " + std::to_string(min_value));
  return value;
}

ProbeArgs parseArgs(int argc, char** argv)
{
  ProbeArgs args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help")
    {
      std::cout << kUsage << std::endl;
      std::exit(0);
    }
    if (i + 1 >= argc)
      usageError(flag + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--terrain")
      args.terrain = value;
    else if (flag == "--gait")
      args.gait = value;
    else if (flag == "--actions")
      args.actions = parseCount(flag, value, 0);
    else if (flag == "--seed")
    {
      args.seed = static_cast<unsigned long long>(parseCount(flag, value, 0));
      args.has_seed = true;
    }
    else if (flag == "--terrains")
      args.terrains_file = value;
    else if (flag == "--snake")
      args.snake_file = value;
    else if (flag == "--gaits")
      args.gaits_file = value;
    else
      usageError("unknown argument '" + flag + "'");
  }
  if (args.terrain.empty())
    usageError("--terrain is required");
  if (args.gait.empty())
    usageError("--gait is required");
  if (args.actions < 0)
    usageError("--actions is required");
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
    const snake_ddqn::TerrainLibrary terrains = snake_ddqn::TerrainLibrary::load(args.terrains_file);
    const snake_ddqn::TerrainConfig& terrain = terrains.get(args.terrain);
    const snake_ddqn::SnakeConfig snake = snake_ddqn::loadSnakeConfig(args.snake_file);
    const snake_ddqn::GaitConfig gaits = snake_ddqn::loadGaitConfig(args.gaits_file);

    double start_yaw = 0.0;  // [rad]
    if (args.has_seed)
    {
      std::mt19937_64 rng(args.seed);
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
      return 3;
    }
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_probe: " << e.what() << std::endl;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_probe: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
