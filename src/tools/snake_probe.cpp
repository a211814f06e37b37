// snake_probe: runs one gait for N actions on one terrain and prints the head's track as JSON lines;
// optionally every link's pose and every joint after each physics step as a CSV file (--trace).
// ROS-free, so `rosrun snake_ddqn snake_probe ...` needs no master.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/gait_generator.h"
#include "snake_ddqn/sim/snake_simulator.h"
#include "package_config_dir.h"
#include "probe_start_heading.h"

namespace
{
struct ProbeArgs
{
  snake_ddqn::RunSources run;
  std::string gait;
  long long actions = -1;
  long long seed = -1;  ///< -1: none
  std::string trace_file;  ///< "" = no trace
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
      "  --trace FILE writes one CSV row after every physics step: t [s]; per link (0 = head) x, y, z [m] and\n"
      "  roll, pitch, yaw [deg] (ZYX Euler angles of the link; pitch > 0 = nose down); per joint (0 next to\n"
      "  the head) angle and target [rad] and servo torque [N m]\n"
      "  exit status: 0 done, 2 bad arguments or configuration (one message on stderr naming the file, key,\n"
      "  value and what was expected), 1 the physics blew up or any other error");
  cli.text("--terrain", args.run.terrain, "terrain name in the terrains file", true, "NAME")
      .text("--gait", args.gait, "gait to run", true, "NAME")
      .integer("--actions", args.actions, 0, std::numeric_limits<long long>::max(), "actions to run", true)
      .integer("--seed", args.seed, 0, std::numeric_limits<long long>::max(), "seed of the start heading")
      .text("--trace", args.trace_file, "CSV file of every link and joint after every physics step", false, "FILE")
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

/// The --trace CSV file: one row after every physics step, columns as the usage text says.
class PoseTrace
{
public:
  /// Creates (truncating) `path`. Throws ConfigError naming --trace and the path when it cannot be written.
  PoseTrace(const std::string& path, int link_count, int joint_count)
    : path_(path), file_(std::fopen(path.c_str(), "w"), &std::fclose)
  {
    if (!file_)
      throw snake_ddqn::ConfigError("--trace '" + path + "': cannot open for writing: " + std::strerror(errno));
    std::string header = "t";
    for (int i = 0; i < link_count; ++i)
      for (const char* c : { "x", "y", "z", "roll", "pitch", "yaw" })
        header += ",link" + std::to_string(i) + "_" + c;
    for (int j = 0; j < joint_count; ++j)
      for (const char* c : { "angle", "target", "torque" })
        header += ",joint" + std::to_string(j) + "_" + c;
    std::fprintf(file_.get(), "%s\n", header.c_str());
  }

  /// The world after a physics step whose servo targets were `targets` [rad].
  void row(const snake_ddqn::SnakeWorld& world, const std::vector<double>& targets)
  {
    constexpr double kDeg = 180.0 / M_PI;
    std::FILE* f = file_.get();
    std::fprintf(f, "%.6f", world.time());
    for (const snake_ddqn::LinkPose& p : world.linkPoses())
    {
      // ZYX Euler angles of the link's rotation (x along the body, z up when it lies upright).
      const snake_ddqn::EulerZyx e = snake_ddqn::eulerZyx(p.qx, p.qy, p.qz, p.qw);
      std::fprintf(f, ",%.6f,%.6f,%.6f,%.4f,%.4f,%.4f", p.x, p.y, p.z, e.roll * kDeg, e.pitch * kDeg, e.yaw * kDeg);
    }
    const std::vector<double> angles = world.jointAngles();
    const std::vector<double> torques = world.jointTorques();
    const double limit = world.snakeConfig().body.joint_limit;
    for (std::size_t j = 0; j < angles.size(); ++j)
      std::fprintf(f, ",%.6f,%.6f,%.5f", angles[j], std::max(-limit, std::min(limit, targets[j])), torques[j]);
    std::fputc('\n', f);
  }

  /// Throws std::runtime_error naming the file when a write failed (e.g. a full disk).
  void close()
  {
    const bool failed = std::ferror(file_.get()) != 0;
    if (std::fclose(file_.release()) != 0 || failed)
      throw std::runtime_error("--trace '" + path_ + "': write failed");
  }

private:
  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
};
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

    const double start_yaw =  // [rad]
        args.seed >= 0 ? snake_ddqn::probeStartHeading(static_cast<unsigned long long>(args.seed)) : 0.0;
    snake_ddqn::SnakeSimulator simulator(snake, gaits, terrain);
    simulator.reset(0.0, 0.0, start_yaw);
    std::unique_ptr<PoseTrace> trace;
    if (!args.trace_file.empty())
      trace = std::make_unique<PoseTrace>(args.trace_file, snake.body.link_count, snake.jointCount());
    std::vector<double> targets;
    long long steps_taken = 0;
    const double x0 = simulator.world().headX();
    const double y0 = simulator.world().headY();

    // Unwrapped heading change, accumulated every physics step so that no turn is lost to wrapping.
    double yaw_change = 0.0;  // [rad]
    double last_yaw = simulator.world().headYaw();
    const auto track_yaw = [&](const snake_ddqn::SnakeWorld& world) {
      const double yaw = world.headYaw();
      yaw_change += snake_ddqn::wrapRadians(yaw - last_yaw);
      last_yaw = yaw;
      if (trace)
      {
        // The targets of the step just taken: the command at its start (SnakeSimulator::executeAction).
        simulator.gaitGenerator().command(static_cast<double>(steps_taken++) * snake.physics.time_step, targets);
        trace->row(world, targets);
      }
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
    if (trace)
      trace->close();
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
