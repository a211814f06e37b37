// Every gait from the start headings of snake_probe --seed on every shipped terrain: no run stalls, i.e. none
// falls below half its terrain's median (rectilinear: distance over 20 start headings; serpentines: turn
// over 5), per physics model. The one known stall of the default model is named exactly (docs/stall.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "probe_start_heading.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_simulator.h"

namespace snake_ddqn
{
namespace
{
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

constexpr int kActions = 20;               ///< actions per run (20 s), as in snake_probe --actions 20
constexpr int kRectilinearStarts = 20;     ///< --seed 0 .. 19
constexpr int kSerpentineStarts = 5;       ///< --seed 0 .. 4
constexpr double kStallShare = 0.5;        ///< a run below this share of its terrain's median stalls [1]

/// What one run did, measured as snake_probe measures it.
struct RunOutcome
{
  double distance = 0.0;  ///< head displacement, start to end [m]
  double turn = 0.0;      ///< unwrapped heading change of the head, accumulated every physics step [deg]
  double max_roll = 0.0;  ///< largest mean |roll| of the links at any physics step [deg]
  bool blown_up = false;
};

/// A run of `gait` for kActions from the origin at snake_probe's start heading of `seed`.
RunOutcome runGait(const RunConfig& run, const TerrainConfig& terrain, Gait gait, int seed)
{
  SnakeSimulator sim(run.snake, run.gaits, terrain);
  sim.reset(0.0, 0.0, probeStartHeading(static_cast<unsigned long long>(seed)));
  const double x0 = sim.world().headX();
  const double y0 = sim.world().headY();
  RunOutcome out;
  double last_yaw = sim.world().headYaw();
  const auto observe = [&](const SnakeWorld& w) {
    const double yaw = w.headYaw();
    out.turn += std::remainder(yaw - last_yaw, 2.0 * M_PI) * 180.0 / M_PI;
    last_yaw = yaw;
    double roll = 0.0;
    const auto poses = w.linkPoses();
    for (const LinkPose& p : poses)
      roll += std::abs(std::atan2(2.0 * (p.qw * p.qx + p.qy * p.qz), 1.0 - 2.0 * (p.qx * p.qx + p.qy * p.qy)));
    out.max_roll = std::max(out.max_roll, roll / static_cast<double>(poses.size()) * 180.0 / M_PI);
  };
  for (int k = 0; k < kActions && !out.blown_up; ++k)
    out.blown_up = !sim.executeAction(gait, observe);
  out.distance = std::hypot(sim.world().headX() - x0, sim.world().headY() - y0);
  return out;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// terrain, gait, seed
using Stall = std::tuple<std::string, std::string, int>;

/// Every run of the survey below half its terrain's median; prints every terrain's median and the stalls.
std::set<Stall> surveyStalls(const std::string& model)
{
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.model = model;
  sources.terrain = "";
  const RunConfig run = loadRunConfig(sources);
  std::set<Stall> stalls;
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& name : run.terrains.names())
  {
    const TerrainConfig& terrain = run.terrains.get(name);
    for (int g = 0; g < kGaitCount; ++g)
    {
      const Gait gait = static_cast<Gait>(g);
      const int starts = gait == Gait::RECTILINEAR ? kRectilinearStarts : kSerpentineStarts;
      // What the gait is for: distance for rectilinear, the turn in its own direction for the serpentines.
      std::vector<RunOutcome> outcomes;
      std::vector<double> achieved;
      for (int seed = 0; seed < starts; ++seed)
      {
        outcomes.push_back(runGait(run, terrain, gait, seed));
        const RunOutcome& o = outcomes.back();
        EXPECT_FALSE(o.blown_up) << model << " " << name << " " << gaitName(gait) << " seed " << seed;
        achieved.push_back(gait == Gait::RECTILINEAR ? o.distance
                                                     : (gait == Gait::LEFT_SERPENTINE ? o.turn : -o.turn));
      }
      const double typical = median(achieved);
      std::printf("[ %s ] %-8s %-16s median %s %7.2f\n", model.c_str(), name.c_str(), gaitName(gait),
                  gait == Gait::RECTILINEAR ? "distance [m]" : "turn [deg]  ", typical);
      for (int seed = 0; seed < starts; ++seed)
        if (achieved[seed] < kStallShare * typical)
        {
          std::printf("[ %s ]   stall: seed %d achieved %.2f, max roll %.1f deg\n", model.c_str(), seed,
                      achieved[seed], outcomes[seed].max_roll);
          stalls.emplace(name, gaitName(gait), seed);
        }
    }
  }
  std::printf("[ %s ] survey took %.1f s\n", model.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return stalls;
}
}  // namespace

TEST(GaitStallTest, ProbeStartHeadingsAreTheOnesTheFiguresQuote)
{
  // snake_probe --seed 3 starts at 21.156 deg (docs/stall.md); the survey uses the same draw.
  EXPECT_NEAR(probeStartHeading(3) * 180.0 / M_PI, 21.156, 0.001);
}

TEST(GaitStallTest, DefaultModelStallsOnlyRectilinearOnConcreteFromSeed3)
{
  // The 120 Hz model's deadbeat servos (kp 1: the whole angle error asked back within one step) rock the
  // arched rectilinear body about its long axis; from seed 3 on concrete, the highest-friction floor, the
  // rocking passes the tipping angle at t = 3-3.75 s and the snake rolls onto its side as one rigid body
  // (every link at 90 deg roll; no joint at its limit, no link against another). On its side the vertical
  // wave pushes sideways and the snake crawls at 0.05 m/s. Every other run of the survey is no stall.
  // docs/stall.md has the evidence; config/models/box_120hz_kp05.yaml is the model without it.
  const std::set<Stall> expected = { Stall("concrete", "rectilinear", 3) };
  EXPECT_EQ(surveyStalls("box_120hz"), expected);
}

TEST(GaitStallTest, SoftServoModelNeverStalls)
{
  EXPECT_EQ(surveyStalls("box_120hz_kp05"), std::set<Stall>());
}

}  // namespace snake_ddqn
