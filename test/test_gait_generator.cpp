// GaitGenerator: the serpenoid formula, the ramp from a straight body, continuity across gait switches.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 1.0 / 240.0;  // sample interval of the continuity checks (the 240 Hz model's physics step) [s]
constexpr int kJoints = 10;

GaitConfig shippedGaits()
{
  return loadGaitConfig(std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/gaits.yaml");
}

/// A hand-made config with recognisable numbers (independent of the shipped tuning).
GaitConfig testGaits()
{
  GaitConfig c;
  c.frequency = 0.5;
  c.action_duration = 2.0;
  c.transition_time = 0.5;
  GaitDefinition rect{ "rectilinear", { 0.8, 0.0, 1.0 }, { 0.0, 0.0, -0.7 } };
  GaitDefinition left{ "left_serpentine", { 0.0, 0.0, 1.0 }, { 0.6, 0.3, -0.7 } };
  GaitDefinition right{ "right_serpentine", { 0.0, 0.0, 1.0 }, { -0.6, -0.3, -0.7 } };
  c.gaits = { rect, left, right };
  return c;
}

double maxJump(const std::vector<double>& a, const std::vector<double>& b)
{
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

/// Largest change of any commanded angle between successive physics steps over `seconds` of random
/// gait switches, one per action (switches at action boundaries, as in the simulator) [rad].
double maxStepJumpWithRandomSwitches(const GaitConfig& config, double seconds, unsigned seed)
{
  GaitGenerator gen(config, kJoints, true);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, kGaitCount - 1);
  const int steps_per_action = static_cast<int>(std::lround(config.action_duration / kDt));
  std::vector<double> prev, now;
  gen.command(0.0, prev);
  double worst = 0.0;
  long long n = 0;
  while (n * kDt < seconds)
  {
    if (n % steps_per_action == 0)
      gen.select(static_cast<Gait>(pick(rng)), n * kDt);
    ++n;
    gen.command(n * kDt, now);
    worst = std::max(worst, maxJump(prev, now));
    prev = now;
  }
  return worst;
}
}  // namespace

TEST(GaitNames, NamesRoundTripAndUnknownThrows)
{
  for (int i = 0; i < kGaitCount; ++i)
    EXPECT_EQ(gaitFromName(gaitName(static_cast<Gait>(i))), static_cast<Gait>(i));
  EXPECT_STREQ(gaitName(Gait::RECTILINEAR), "rectilinear");
  EXPECT_STREQ(gaitName(Gait::LEFT_SERPENTINE), "left_serpentine");
  EXPECT_STREQ(gaitName(Gait::RIGHT_SERPENTINE), "right_serpentine");
  try
  {
    gaitFromName("sidewinding");
    FAIL() << "no exception";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("rectilinear"), std::string::npos) << e.what();
  }
}

TEST(GaitGenerator, RejectsAWrongActionSpace)
{
  GaitConfig c = testGaits();
  c.gaits.pop_back();
  EXPECT_THROW(GaitGenerator(c, kJoints, true), ConfigError);
  c = testGaits();
  std::swap(c.gaits[1], c.gaits[2]);
  EXPECT_THROW(GaitGenerator(c, kJoints, true), ConfigError);
  EXPECT_THROW(GaitGenerator(testGaits(), 0, true), ConfigError);
}

TEST(GaitGenerator, StraightBodyAfterResetAndBeforeAnyGait)
{
  GaitGenerator gen(testGaits(), kJoints, true);
  std::vector<double> q;
  gen.command(0.0, q);
  ASSERT_EQ(q.size(), static_cast<std::size_t>(kJoints));
  for (double a : q)
    EXPECT_EQ(a, 0.0);
  gen.select(Gait::LEFT_SERPENTINE, 0.0);
  gen.command(0.0, q);
  for (double a : q)
    EXPECT_EQ(a, 0.0) << "the first gait must ramp up from a straight body";
  gen.command(3.0, q);
  EXPECT_GT(maxJump(q, std::vector<double>(kJoints, 0.0)), 0.1);
  gen.reset();
  gen.command(3.0, q);
  for (double a : q)
    EXPECT_EQ(a, 0.0) << "reset() forgets the gait";
}

TEST(GaitGenerator, SteadyStateIsTheCompoundSerpenoid)
{
  const GaitConfig c = testGaits();
  for (bool first_is_pitch : { true, false })
  {
    for (int g = 0; g < kGaitCount; ++g)
    {
      GaitGenerator gen(c, kJoints, first_is_pitch);
      gen.select(static_cast<Gait>(g), 0.0);
      EXPECT_EQ(gen.currentGait(), static_cast<Gait>(g));
      std::vector<double> q;
      for (double t : { 0.6, 1.37, 4.2 })  // after the 0.5 s transition
      {
        gen.command(t, q);
        for (int k = 0; k < kJoints; ++k)
        {
          const bool pitch = ((k % 2) == 0) == first_is_pitch;
          EXPECT_EQ(gen.isPitchJoint(k), pitch);
          const SerpenoidWave& w = pitch ? c.gaits[g].pitch : c.gaits[g].yaw;
          const double expected = w.offset + w.amplitude * std::sin(2 * kPi * c.frequency * t + (k / 2) * w.phase_lag);
          EXPECT_NEAR(q[k], expected, 1e-12) << "gait " << g << " joint " << k << " t " << t;
        }
      }
    }
  }
}

TEST(GaitGenerator, TurningGaitsBendTheRightWay)
{
  // Mean yaw-joint angle over a period: positive (bent left, counter-clockwise) for left_serpentine,
  // negative for right_serpentine, zero for rectilinear; and the shipped right turn mirrors the left.
  const GaitConfig c = shippedGaits();
  double mean[kGaitCount] = { 0, 0, 0 };
  for (int g = 0; g < kGaitCount; ++g)
  {
    GaitGenerator gen(c, kJoints, true);
    gen.select(static_cast<Gait>(g), 0.0);
    std::vector<double> q;
    const int n = 240;
    for (int i = 0; i < n; ++i)
    {
      gen.command(5.0 + i / (n * c.frequency), q);
      for (int k = 1; k < kJoints; k += 2)
        mean[g] += q[k] / (n * kJoints / 2);
    }
  }
  EXPECT_NEAR(mean[0], 0.0, 1e-9);
  EXPECT_GT(mean[1], 0.1);
  EXPECT_LT(mean[2], -0.1);
  EXPECT_NEAR(c.gaits[2].yaw.amplitude, -c.gaits[1].yaw.amplitude, 1e-12);
  EXPECT_NEAR(c.gaits[2].yaw.offset, -c.gaits[1].yaw.offset, 1e-12);
}

TEST(GaitGenerator, SwitchesAreContinuous)
{
  // Between two physics steps a command may change by the wave's own rate plus the blend's, never jump.
  // Bound: 2 pi f A (the wave) + 1.5 * |change| / (transition / 2) (the fastest smoothstep half) ~ 10
  // rad/s for the shipped gaits, i.e. 0.045 rad per 1/240 s step; a jump between gaits is ~1 rad.
  const double shipped = maxStepJumpWithRandomSwitches(shippedGaits(), 600.0, 1);
  std::printf("shipped gaits: max command change per physics step %.4f rad (%.1f rad/s)\n", shipped, shipped / kDt);
  EXPECT_LT(shipped, 0.05) << "max change of a commanded angle per step [rad]";
  EXPECT_GT(shipped, 0.005) << "the test must see the gaits move at all";

  const double custom = maxStepJumpWithRandomSwitches(testGaits(), 600.0, 2);
  EXPECT_LT(custom, 0.04);

  // The same switches without blending jump: the bound above can fail.
  GaitConfig abrupt = shippedGaits();
  abrupt.transition_time = 0.0;
  EXPECT_GT(maxStepJumpWithRandomSwitches(abrupt, 600.0, 1), 0.3);
}

TEST(GaitGenerator, SwitchInTheMiddleOfATransitionIsContinuous)
{
  GaitGenerator gen(shippedGaits(), kJoints, true);
  gen.select(Gait::RECTILINEAR, 0.0);
  std::vector<double> before, after;
  // Switch while the previous blend is still under way, several times in a row.
  double t = 1.0;
  for (int g : { 1, 2, 0, 2, 1 })
  {
    gen.command(t, before);
    gen.select(static_cast<Gait>(g), t);
    gen.command(t, after);
    EXPECT_LT(maxJump(before, after), 1e-12) << "select() itself must not move the command";
    t += 0.13;
  }
}

TEST(GaitGenerator, StraightensBeforeLifting)
{
  // From a turn to rectilinear the yaw bend goes in the first half of the transition and the pitch wave
  // grows only in the second half: lifting a curved body rolls the snake over.
  GaitConfig c = shippedGaits();
  GaitGenerator gen(c, kJoints, true);
  gen.select(Gait::LEFT_SERPENTINE, 0.0);
  const double t_switch = 3.0;
  gen.select(Gait::RECTILINEAR, t_switch);
  std::vector<double> q;
  const double half = t_switch + c.transition_time / 2;
  for (double t = t_switch; t <= t_switch + c.transition_time; t += kDt)
  {
    gen.command(t, q);
    double yaw = 0.0, pitch = 0.0;
    for (int k = 0; k < kJoints; ++k)
      (gen.isPitchJoint(k) ? pitch : yaw) = std::max(gen.isPitchJoint(k) ? pitch : yaw, std::abs(q[k]));
    if (t <= half)
      EXPECT_LT(pitch, 1e-12) << "t " << t;
    if (t >= half)
      EXPECT_LT(yaw, 1e-9) << "t " << t;
  }
}

}  // namespace snake_ddqn

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
