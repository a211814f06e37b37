// A lab's faults between the snake and its controller: each fault alone does what its key says, in whole
// physics steps, seeded; with all of them off poses and commands pass unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/sim/lab_faults.h"

namespace snake_ddqn
{
namespace
{
constexpr double kTimeStep = 1.0 / 120.0;  // the 120 Hz model's physics step [s]
constexpr int kJoints = 3;

MeasuredPose truthAt(long long step)
{
  return MeasuredPose{ step, kTimeStep * step, 0.01 * step, -0.02 * step, 0.001 * step };
}

TEST(LabFaults, WithEveryFaultOffPosesAndCommandsPassUnchanged)
{
  LabFaults faults(LabFaultsConfig{}, kTimeStep, kJoints);
  for (long long step = 0; step < 50; ++step)
  {
    const auto arrived = faults.pose(truthAt(step));
    ASSERT_TRUE(arrived.has_value());
    EXPECT_EQ(arrived->step, step);
    EXPECT_EQ(arrived->x, truthAt(step).x);
    EXPECT_EQ(arrived->yaw, truthAt(step).yaw);
    const std::vector<double> positions = { 0.1 * step, -0.3, 1.0 / 3.0 }, velocities = { 1.0, 2.0, -0.5 };
    faults.command(step, positions, velocities);
    const ServoTargets acting = faults.servo(step);
    EXPECT_EQ(acting.positions, positions);
    EXPECT_EQ(acting.velocities, velocities);
  }
}

TEST(LabFaults, APoseCapturedAtTArrivesAtTPlusTheLatency)
{
  LabFaultsConfig config;
  config.pose_latency = 0.1;  // 12 steps of 1/120 s
  LabFaults faults(config, kTimeStep, kJoints);
  for (long long step = 0; step < 12; ++step)
    EXPECT_FALSE(faults.pose(truthAt(step)).has_value()) << "step " << step;
  for (long long step = 12; step < 40; ++step)
  {
    const auto arrived = faults.pose(truthAt(step));
    ASSERT_TRUE(arrived.has_value());
    EXPECT_EQ(arrived->step, step - 12);  // stamped with its capture
    EXPECT_EQ(arrived->x, truthAt(step - 12).x);
  }
  faults.reset(0, std::vector<double>(kJoints, 0.0));
  EXPECT_FALSE(faults.pose(truthAt(0)).has_value()) << "a reset drops the poses in flight";
}

TEST(LabFaults, APoseRateBelowThePhysicsRateCapturesEveryKthStep)
{
  LabFaultsConfig config;
  config.pose_rate = 30.0;  // [Hz]: every 4th step of 120 Hz
  config.pose_latency = 0.025;  // 3 steps
  LabFaults faults(config, kTimeStep, kJoints);
  for (long long step = 0; step < 40; ++step)
  {
    const auto arrived = faults.pose(truthAt(step));
    EXPECT_EQ(arrived.has_value(), step % 4 == 3) << "step " << step;
    if (arrived)
    {
      EXPECT_EQ(arrived->step, step - 3);
      EXPECT_EQ(arrived->time, kTimeStep * (step - 3));
    }
  }
}

TEST(LabFaults, TheNoiseHasTheSetSpreadAndIsSeeded)
{
  LabFaultsConfig config;
  config.pose_noise_position = 0.02;          // [m]
  config.pose_noise_yaw = 3.0 * M_PI / 180.0;  // [rad]
  config.seed = 5;
  LabFaults faults(config, kTimeStep, kJoints);
  faults.reset(77, std::vector<double>(kJoints, 0.0));
  const int n = 20000;
  double sum_x = 0.0, sum_xx = 0.0, sum_yy = 0.0, sum_yaw2 = 0.0;
  std::vector<double> first;
  for (long long step = 0; step < n; ++step)
  {
    const MeasuredPose truth = truthAt(step);
    const MeasuredPose measured = *faults.pose(truth);
    const double ex = measured.x - truth.x, ey = measured.y - truth.y;
    const double eyaw = std::remainder(measured.yaw - truth.yaw, 2.0 * M_PI);
    sum_x += ex;
    sum_xx += ex * ex;
    sum_yy += ey * ey;
    sum_yaw2 += eyaw * eyaw;
    if (step < 5)
      first.push_back(ex);
  }
  // The sample deviation of 20000 normal draws is within 2% of the true one (its own spread is 0.5%).
  EXPECT_NEAR(std::sqrt(sum_xx / n), 0.02, 0.02 * 0.02);
  EXPECT_NEAR(std::sqrt(sum_yy / n), 0.02, 0.02 * 0.02);
  EXPECT_NEAR(std::sqrt(sum_yaw2 / n), config.pose_noise_yaw, 0.02 * config.pose_noise_yaw);
  EXPECT_NEAR(sum_x / n, 0.0, 4.0 * 0.02 / std::sqrt(n));  // unbiased, within four standard errors

  faults.reset(77, std::vector<double>(kJoints, 0.0));
  for (long long step = 0; step < 5; ++step)
    EXPECT_EQ(faults.pose(truthAt(step))->x - truthAt(step).x, first[step]) << "the same seeds, the same draws";
  faults.reset(78, std::vector<double>(kJoints, 0.0));
  EXPECT_NE(faults.pose(truthAt(0))->x - truthAt(0).x, first[0]) << "another episode, other draws";
}

TEST(LabFaults, DropsAtTheSetRateAndTheStreamStops)
{
  LabFaultsConfig config;
  config.pose_drop_rate = 0.1;
  config.pose_stops_after = 100.0;  // [s]: step 12000
  LabFaults faults(config, kTimeStep, kJoints);
  int arrived = 0;
  for (long long step = 0; step < 12000; ++step)
    arrived += faults.pose(truthAt(step)).has_value() ? 1 : 0;
  // 12000 draws at 10%: 1200 dropped, with a standard deviation of 33.
  EXPECT_NEAR(12000 - arrived, 1200, 4 * 33);
  for (long long step = 12000; step < 12100; ++step)
    EXPECT_FALSE(faults.pose(truthAt(step)).has_value()) << "step " << step;
}

TEST(LabFaults, ACommandActsAfterTheCommandLatency)
{
  LabFaultsConfig config;
  config.command_latency = 0.05;  // 6 steps
  LabFaults faults(config, kTimeStep, kJoints);
  faults.reset(0, { 0.5, 0.5, 0.5 });
  faults.command(10, { 1.0, 2.0, 3.0 }, { 0.1, 0.2, 0.3 });
  for (long long step = 10; step < 16; ++step)
    EXPECT_EQ(faults.servo(step).positions, std::vector<double>({ 0.5, 0.5, 0.5 })) << "step " << step;
  const ServoTargets acting = faults.servo(16);
  EXPECT_EQ(acting.positions, std::vector<double>({ 1.0, 2.0, 3.0 }));
  EXPECT_EQ(acting.velocities, std::vector<double>({ 0.1, 0.2, 0.3 }));
}

TEST(LabFaults, TheServoLagsWithItsTimeConstant)
{
  LabFaultsConfig config;
  config.servo_time_constant = 0.1;  // 12 steps
  LabFaults faults(config, kTimeStep, kJoints);
  faults.command(0, { 1.0, 0.0, -1.0 }, { 0.0, 0.0, 0.0 });
  ServoTargets acting;
  for (long long step = 0; step < 12; ++step)
    acting = faults.servo(step);
  // A step response after one time constant: 1 - e^-1 of the way.
  EXPECT_NEAR(acting.positions[0], 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(acting.positions[2], -(1.0 - std::exp(-1.0)), 1e-12);
  // The velocity is the lagged target's rate over the last step: (1/tau) e^(-t/tau) approximately.
  EXPECT_NEAR(acting.velocities[0], 10.0 * std::exp(-1.0), 0.5);
}

TEST(LabFaults, AStuckJointHoldsItsTargetFromItsTime)
{
  LabFaultsConfig config;
  config.stuck_joint = 1;
  config.stuck_after = 0.5;  // step 60
  LabFaults faults(config, kTimeStep, kJoints);
  for (long long step = 0; step < 100; ++step)
  {
    faults.command(step, { 0.01 * step, 0.01 * step, 0.01 * step }, { 1.2, 1.2, 1.2 });
    const ServoTargets acting = faults.servo(step);
    EXPECT_DOUBLE_EQ(acting.positions[0], 0.01 * step);
    EXPECT_DOUBLE_EQ(acting.positions[1], 0.01 * std::min<long long>(step, 60)) << "step " << step;
    EXPECT_EQ(acting.velocities[1], step >= 60 ? 0.0 : 1.2);
  }
}

TEST(LabFaults, ConfigIsReadAndBadValuesNamed)
{
  ConfigReader reader(YAML::Load("{pose_latency: 0.1, pose_drop_rate: 0.2, stuck_joint: 2, seed: 9}"), "faults");
  const LabFaultsConfig config = labFaultsConfigFrom(reader, kJoints, kTimeStep);
  EXPECT_EQ(config.pose_latency, 0.1);
  EXPECT_EQ(config.pose_drop_rate, 0.2);
  EXPECT_EQ(config.stuck_joint, 2);
  EXPECT_EQ(config.seed, 9u);
  EXPECT_TRUE(config.anyPoseFault());
  EXPECT_TRUE(config.anyCommandFault());
  EXPECT_FALSE(LabFaultsConfig{}.anyPoseFault());
  EXPECT_FALSE(LabFaultsConfig{}.anyCommandFault());

  const auto refused = [](const char* yaml) -> std::string {
    ConfigReader bad(YAML::Load(yaml), "faults");
    try
    {
      labFaultsConfigFrom(bad, kJoints, kTimeStep);
    }
    catch (const ConfigError& e)
    {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refused("{pose_drop_rate: 1.5}").find("pose_drop_rate"), std::string::npos);
  EXPECT_NE(refused("{stuck_joint: 3}").find("stuck_joint"), std::string::npos);
  EXPECT_NE(refused("{stuck_joint: 3}").find("0 to 2"), std::string::npos);
  EXPECT_NE(refused("{pose_latncy: 0.1}").find("did you mean 'pose_latency'"), std::string::npos);
  EXPECT_NE(refused("{pose_rate: 50}").find("120 Hz) divided by a whole number"), std::string::npos);
  EXPECT_NE(refused("{pose_rate: 240}").find("pose_rate"), std::string::npos);
  EXPECT_NE(refused("{pose_noise_position: -0.01}").find("pose_noise_position"), std::string::npos);
}

}  // namespace
}  // namespace snake_ddqn
