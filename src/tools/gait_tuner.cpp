// Measures what each gait does on each terrain (speed, turning rate) and how fast the physics runs, with
// parameters overridable on the command line; used to tune config/gaits.yaml, snake.yaml, terrains.yaml.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_simulator.h"

namespace
{
using namespace snake_ddqn;

double wrap(double a)
{
  while (a > M_PI)
    a -= 2 * M_PI;
  while (a <= -M_PI)
    a += 2 * M_PI;
  return a;
}

const char* const kSetHelp =
    "override KEY=VALUE (repeatable), checked like a config file's value; KEY: frequency | action_duration |\n"
    "      transition_time | <gait>.<pitch|yaw>.<amplitude|offset|phase_lag> | physics.<field> | body.<field> |\n"
    "      terrain.<field> (every terrain) | <terrain>.<field>";

/// The --set KEY=VALUE overrides as a mapping of run-configuration sections; `terrains` are the names that
/// "terrain.<field>" and "<terrain>.<field>" refer to. The values stay text: the config readers check them.
YAML::Node setOverrides(const std::vector<std::string>& sets, const std::vector<std::string>& terrains)
{
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& s : sets)
  {
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw ConfigError("--set '" + s + "': expected KEY=VALUE");
    const std::string key = s.substr(0, eq);
    const YAML::Node value(s.substr(eq + 1));
    const auto dot = key.find('.');
    const std::string head = key.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : key.substr(dot + 1);
    const bool is_terrain = std::find(terrains.begin(), terrains.end(), head) != terrains.end();
    const bool is_gait = head == gaitName(Gait::RECTILINEAR) || head == gaitName(Gait::LEFT_SERPENTINE) ||
                         head == gaitName(Gait::RIGHT_SERPENTINE);
    if (key == "frequency" || key == "action_duration" || key == "transition_time")
      root["gaits"][key] = value;
    else if ((head == "physics" || head == "body") && !rest.empty())
      root["snake"][head][rest] = value;
    else if (head == "terrain" && !rest.empty())
      for (const auto& name : terrains)
        root["terrains"][name][rest] = value;
    else if (is_terrain && !rest.empty())
      root["terrains"][head][rest] = value;
    else if (is_gait && rest.find('.') != std::string::npos)
      root["gaits"]["gaits"][head][rest.substr(0, rest.find('.'))][rest.substr(rest.find('.') + 1)] = value;
    else
      throw ConfigError("--set '" + s + "': unknown key '" + key + "': expected " + kSetHelp);
  }
  return root;
}

/// ZYX (yaw-pitch-roll) roll of a link [rad]: rotation about its own forward axis.
double linkRoll(const LinkPose& p)
{
  const double r21 = 2.0 * (p.qy * p.qz + p.qw * p.qx);
  const double r22 = 1.0 - 2.0 * (p.qx * p.qx + p.qy * p.qy);
  return std::atan2(r21, r22);
}

double meanRoll(const std::vector<LinkPose>& poses)
{
  double sum = 0.0;
  for (const auto& p : poses)
    sum += std::abs(linkRoll(p));
  return sum / static_cast<double>(poses.size());
}

struct Result
{
  double forward_speed;  ///< displacement along the start heading / time [m/s]
  double path_speed;     ///< distance between successive action-end positions / time [m/s]
  double turn_rate;      ///< heading change / time [deg/s]
  double lateral;        ///< displacement sideways of the start heading [m]
  bool blown_up;
};
}  // namespace

int main(int argc, char** argv)
{
  RunSources sources;
  sources.config_dir = SNAKE_DDQN_SOURCE_DIR "/config";
  std::string terrain_sel = "all", gait_sel = "all";
  int actions = 10, warmup = 1;
  bool trace = false;
  int fine = 0;   // print the body every `fine` physics steps
  int bench = 0;  // > 0: only time this many random actions per terrain
  double yaw_start = 0.0;  // start heading [rad]
  std::string sequence;  // e.g. "LLLRRR": run this gait sequence (S straight, L left, R right)
  int policy_episodes = 0;  // > 0: run a bang-bang heading policy to random goals (the paper's task)
  double policy_threshold = 20.0;  // |beta| above which the policy turns [deg]
  std::vector<std::string> sets;
  CommandLine cli("gait_tuner", "  exit status: 0 done, 2 bad arguments or configuration, 1 any other error");
  cli.text("--config", sources.config_dir, "config directory", false, "DIR")
      .text("--model", sources.model, kModelOptionHelp, false, "NAME|FILE")
      .text("--terrain", terrain_sel, "terrain name, or all", false, "NAME")
      .text("--gait", gait_sel, "gait name, or all", false, "NAME")
      .integer("--actions", actions, 1, 1000000, "measured actions per gait")
      .integer("--warmup", warmup, 0, 1000000, "actions before measuring")
      .flag("--trace", trace, "print the head after every action")
      .integer("--fine", fine, 0, 1000000, "print the body every N physics steps (with --sequence)")
      .integer("--bench", bench, 0, 100000000, "only time N random actions per terrain")
      .number("--yaw", yaw_start, -M_PI, M_PI, "start heading [rad]")
      .text("--sequence", sequence, "run this gait sequence: S straight, L left, R right")
      .integer("--policy", policy_episodes, 0, 1000000, "episodes of a bang-bang heading policy")
      .number("--threshold", policy_threshold, 0.0, 180.0, "|beta| above which the policy turns [deg]")
      .list("--set", sets, kSetHelp);
  cli.parse(argc, argv);
  try
  {
    sources.terrain = terrain_sel == "all" ? "" : terrain_sel;
    RunConfig run = loadRunConfig(sources);
    if (!sets.empty())
    {
      sources.overrides = setOverrides(sets, run.terrains.names());
      sources.overrides_source = "--set";
      run = loadRunConfig(sources);
    }
    const SnakeConfig& snake = run.snake;
    const GaitConfig& gaits = run.gaits;
    std::map<std::string, TerrainConfig> terrains;
    for (const auto& n : run.terrains.names())
      terrains[n] = run.terrains.get(n);

    std::vector<std::string> terrain_names;
    for (const auto& n : run.terrains.names())
      if (terrain_sel == "all" || terrain_sel == n)
        terrain_names.push_back(n);

    long long total_steps = 0;
    double total_seconds = 0.0;
    if (!sequence.empty())
    {
      // S = rectilinear (straight), L = left_serpentine, R = right_serpentine; one line per action with
      // the head yaw and the tail-to-head chord direction, and with --fine the body within actions.
      for (const auto& tn : terrain_names)
      {
        SnakeSimulator sim(snake, gaits, terrains[tn]);
        sim.reset(0, 0, yaw_start);
        int counter = 0;
        auto print = [&](const SnakeWorld& w, const char* tag) {
          const auto poses = w.linkPoses();
          const LinkPose& h = poses.front();
          const LinkPose& t = poses.back();
          std::printf("%s t=%6.3f head=(%6.3f,%6.3f) yaw=%7.1f chord=%7.1f roll head %5.0f mean %5.0f\n", tag, w.time(),
                      h.x, h.y, w.headYaw() * 180 / M_PI, std::atan2(h.y - t.y, h.x - t.x) * 180 / M_PI,
                      linkRoll(h) * 180 / M_PI, meanRoll(poses) * 180 / M_PI);
        };
        auto observer = [&](const SnakeWorld& w) {
          if (fine > 0 && ++counter % fine == 0)
            print(w, "      ");
        };
        std::printf("%s\n", tn.c_str());
        for (char c : sequence)
        {
          const Gait g = c == 'L' ? Gait::LEFT_SERPENTINE : c == 'R' ? Gait::RIGHT_SERPENTINE : Gait::RECTILINEAR;
          sim.executeAction(g, observer);
          print(sim.world(), gaitName(g));
        }
      }
      return kExitSuccess;
    }
    if (policy_episodes > 0)
    {
      // The paper's task in a 6 x 4 m arena: goal >= 2 m from the start, done within 1 m, 100 actions max.
      // A hand-written policy (turn towards the goal while |beta| > threshold, else rectilinear) shows
      // whether the gaits make the task solvable and how many actions it takes.
      for (const auto& tn : terrain_names)
      {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> ux(-2.5, 2.5), uy(-1.5, 1.5), uyaw(-M_PI, M_PI);
        SnakeSimulator sim(snake, gaits, terrains[tn]);
        int successes = 0, within40 = 0;
        long long steps_sum = 0;
        int worst = 0;
        for (int e = 0; e < policy_episodes; ++e)
        {
          double sx, sy, gx, gy;
          do
          {
            sx = ux(rng);
            sy = uy(rng);
            gx = ux(rng);
            gy = uy(rng);
          } while (std::hypot(gx - sx, gy - sy) < 2.0);
          sim.reset(sx, sy, uyaw(rng));
          int n = 0;
          bool done = false;
          while (n < 100 && !done)
          {
            const SnakeWorld& w = sim.world();
            const double beta = wrap(std::atan2(gy - w.headY(), gx - w.headX()) - w.headYaw()) * 180 / M_PI;
            const Gait g = beta > policy_threshold    ? Gait::LEFT_SERPENTINE
                           : beta < -policy_threshold ? Gait::RIGHT_SERPENTINE
                                                      : Gait::RECTILINEAR;
            sim.executeAction(g);
            ++n;
            if (trace)
            {
              double roll = 0.0, zmax = 0.0;
              for (const auto& p : sim.world().linkPoses())
              {
                roll = std::max(roll, std::abs(std::asin(std::max(-1.0, std::min(1.0, 2.0 * (p.qy * p.qz + p.qw * p.qx))))));
                zmax = std::max(zmax, p.z);
              }
              std::printf("  ep %d n %d %-16s beta %7.1f -> head (%6.2f,%6.2f) yaw %7.1f dist %5.2f roll %4.0f zmax %.2f\n", e, n,
                          gaitName(g), beta, sim.world().headX(), sim.world().headY(), sim.world().headYaw() * 180 / M_PI,
                          std::hypot(gx - sim.world().headX(), gy - sim.world().headY()), roll * 180 / M_PI, zmax);
            }
            done = std::hypot(gx - sim.world().headX(), gy - sim.world().headY()) < 1.0;
          }
          if (done)
          {
            ++successes;
            steps_sum += n;
            within40 += n <= 40;
            worst = std::max(worst, n);
          }
        }
        std::printf("policy %-10s success %d/%d, within 40 actions %d, mean actions %.1f, worst %d\n", tn.c_str(),
                    successes, policy_episodes, within40, successes ? double(steps_sum) / successes : 0.0, worst);
      }
      return kExitSuccess;
    }
    if (bench > 0)
    {
      // Random gait switches (fixed seed), the snake put back at the origin every 40 actions.
      std::mt19937 rng(1);
      std::uniform_int_distribution<int> pick(0, kGaitCount - 1);
      int failures = 0;
      for (const auto& tn : terrain_names)
      {
        SnakeSimulator sim(snake, gaits, terrains[tn]);
        const std::clock_t t0 = std::clock();
        int terrain_failures = 0;
        std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a over the link poses at every reset and the end
        auto hashPoses = [&hash](const std::vector<LinkPose>& poses) {
          const auto* bytes = reinterpret_cast<const unsigned char*>(poses.data());
          for (std::size_t k = 0; k < poses.size() * sizeof(LinkPose); ++k)
            hash = (hash ^ bytes[k]) * 1099511628211ULL;
        };
        for (int i = 0; i < bench; ++i)
        {
          if (i % 40 == 0)
          {
            hashPoses(sim.world().linkPoses());
            sim.reset(0, 0, 0);
          }
          if (!sim.executeAction(static_cast<Gait>(pick(rng))))
            ++terrain_failures;
          total_steps += sim.stepsPerAction();
        }
        hashPoses(sim.world().linkPoses());
        total_seconds += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
        failures += terrain_failures;
        std::printf("bench %-10s %d actions (%.0f simulated s): %d blow-ups, state hash %016llx\n", tn.c_str(), bench,
                    bench * gaits.action_duration, terrain_failures, static_cast<unsigned long long>(hash));
      }
      std::printf("bench: %lld steps in %.2f s CPU = %.0f steps/s, real-time factor %.0f, %d blow-ups\n", total_steps,
                  total_seconds, total_steps / total_seconds, total_steps * snake.physics.time_step / total_seconds,
                  failures);
      return kExitSuccess;
    }
    std::printf("%-10s %-17s %9s %9s %9s %9s | per action: %-15s %-15s %s | %s %s %s | %s %s %s\n", "terrain", "gait",
                "fwd[m/s]", "path[m/s]", "turn[d/s]", "lat[m]", "turn min..max", "step min..max", "turn rms", "track[rad]",
                "sink[mm]", "roll[deg]", "torque_rms[Nm]", "torque_peak[Nm]", "at_limit[%]");
    for (const auto& tn : terrain_names)
    {
      for (int g = 0; g < kGaitCount; ++g)
      {
        const Gait gait = static_cast<Gait>(g);
        if (gait_sel != "all" && gait_sel != gaitName(gait))
          continue;
        SnakeSimulator sim(snake, gaits, terrains[tn]);
        sim.reset(0, 0, yaw_start);
        const std::clock_t t0 = std::clock();
        for (int i = 0; i < warmup; ++i)
          sim.executeAction(gait);
        double x0 = sim.world().headX(), y0 = sim.world().headY(), yaw0 = sim.world().headYaw();
        double yaw_prev = yaw0, turned = 0.0, path = 0.0, px = x0, py = y0;
        double err_sq = 0.0, z_min = 1e9, tilt_max = 0.0;
        double torque_sq = 0.0, torque_peak = 0.0;  // [N m^2], [N m]
        long long err_n = 0, at_limit = 0;
        double turn_min = 1e9, turn_max = -1e9, turn_sq = 0.0, step_min = 1e9, step_max = -1e9;
        bool ok = true;
        for (int i = 0; i < actions && ok; ++i)
        {
          int counter = 0;
          auto observer = [&](const SnakeWorld& w) {
            // Servo tracking error: commanded (at this step's start) vs reached angle after the step.
            const std::vector<double> q = w.jointAngles();
            std::vector<double> cmd;
            sim.gaitGenerator().command(w.time(), cmd);
            for (std::size_t k = 0; k < q.size(); ++k)
            {
              const double lim = snake.body.joint_limit;
              const double e = std::max(-lim, std::min(lim, cmd[k])) - q[k];
              err_sq += e * e;
              ++err_n;
            }
            for (double torque : w.jointTorques())
            {
              torque_sq += torque * torque;
              torque_peak = std::max(torque_peak, std::abs(torque));
              at_limit += std::abs(torque) >= 0.99 * snake.body.motor_torque_limit;
            }
            for (const auto& p : w.linkPoses())
            {
              z_min = std::min(z_min, p.z);
              // Roll of the link: elevation of its sideways (y) axis [deg]; pitch and yaw leave it horizontal.
              const double side_z = 2.0 * (p.qy * p.qz + p.qw * p.qx);
              tilt_max = std::max(tilt_max, std::abs(std::asin(std::max(-1.0, std::min(1.0, side_z)))) * 180 / M_PI);
            }
            if (fine <= 0 || ++counter % fine != 0)
              return;
            const auto poses = w.linkPoses();
            const LinkPose& h = poses.front();
            const LinkPose& t = poses.back();
            double cx = 0, cy = 0, cz = 0, zmax = 0;
            for (const auto& p : poses)
            {
              cx += p.x / poses.size();
              cy += p.y / poses.size();
              cz += p.z / poses.size();
              zmax = std::max(zmax, p.z);
            }
            std::printf("      t=%6.3f head=(%6.3f,%6.3f) yaw=%7.1f body_dir=%7.1f com=(%6.3f,%6.3f,%5.3f) zmax=%5.3f\n",
                        w.time(), h.x, h.y, w.headYaw() * 180 / M_PI, std::atan2(h.y - t.y, h.x - t.x) * 180 / M_PI,
                        cx, cy, cz, zmax);
          };
          ok = sim.executeAction(gait, observer);
          const SnakeWorld& w = sim.world();
          const double dyaw = wrap(w.headYaw() - yaw_prev) * 180 / M_PI;
          turned += dyaw * M_PI / 180;
          turn_min = std::min(turn_min, dyaw);
          turn_max = std::max(turn_max, dyaw);
          turn_sq += dyaw * dyaw;
          yaw_prev = w.headYaw();
          const double step = std::hypot(w.headX() - px, w.headY() - py);
          step_min = std::min(step_min, step);
          step_max = std::max(step_max, step);
          path += step;
          px = w.headX();
          py = w.headY();
          if (trace)
            std::printf("    t=%6.2f x=%7.3f y=%7.3f yaw=%7.1f deg\n", w.time(), w.headX(), w.headY(),
                        w.headYaw() * 180 / M_PI);
        }
        total_seconds += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;  // CPU time of this thread
        total_steps += static_cast<long long>(sim.stepsPerAction()) * (actions + warmup);
        const double T = actions * gaits.action_duration;
        const double dx = px - x0, dy = py - y0;
        Result r;
        r.forward_speed = (dx * std::cos(yaw0) + dy * std::sin(yaw0)) / T;
        r.lateral = -dx * std::sin(yaw0) + dy * std::cos(yaw0);
        r.path_speed = path / T;
        r.turn_rate = turned / T * 180 / M_PI;
        r.blown_up = !ok;
        std::printf("%-10s %-17s %9.3f %9.3f %9.1f %9.3f | %6.1f..%6.1f  %5.3f..%5.3f  %5.1f | %6.3f %6.1f %5.0f | %6.3f %6.3f %6.2f%s\n",
                    tn.c_str(), gaitName(gait), r.forward_speed, r.path_speed, r.turn_rate, r.lateral, turn_min, turn_max,
                    step_min, step_max, std::sqrt(turn_sq / std::max(1, actions)),
                    std::sqrt(err_sq / std::max<long long>(1, err_n)), (snake.body.link_height / 2 - z_min) * 1000,
                    tilt_max, std::sqrt(torque_sq / std::max<long long>(1, err_n)), torque_peak,
                    100.0 * static_cast<double>(at_limit) / static_cast<double>(std::max<long long>(1, err_n)),
                    r.blown_up ? "  BLOWN UP" : "");
      }
    }
    std::printf("physics: %lld steps in %.2f s CPU = %.0f steps/s, real-time factor %.0f\n", total_steps, total_seconds,
                total_steps / total_seconds, total_steps * snake.physics.time_step / total_seconds);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "gait_tuner: " << e.what() << "\n";
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "gait_tuner: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
  return kExitSuccess;
}
