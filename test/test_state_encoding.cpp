// The paper's state encoding (Eq. 8-11) and reward (Eq. 12) on hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

// The expected V^i of Eq. 11, written out by hand: value at each listed index, 0 elsewhere.
void expectVector(const std::array<float, kStateBins>& v, const std::vector<std::pair<int, float>>& nonzero)
{
  std::array<float, kStateBins> expected{};
  for (const auto& [j, value] : nonzero)
    expected[j] = value;
  for (int j = 0; j < kStateBins; ++j)
    EXPECT_EQ(v[j], expected[j]) << "component j = " << j;
}

TEST(StateEncoding, WrapDegrees)
{
  EXPECT_DOUBLE_EQ(wrapDegrees(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(180.0), 180.0);   // both ends of [-180, 180] are kept
  EXPECT_DOUBLE_EQ(wrapDegrees(-180.0), -180.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(-360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(765.0), 45.0);
  EXPECT_DOUBLE_EQ(wrapDegrees(-350.0), 10.0);
}

TEST(StateEncoding, WrapRadiansIntoMinusPiExcludedToPi)
{
  EXPECT_DOUBLE_EQ(wrapRadians(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapRadians(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapRadians(-M_PI), M_PI);  // -pi is excluded: the same heading as pi
  EXPECT_DOUBLE_EQ(wrapRadians(3.0 * M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapRadians(-1.5 * M_PI), 0.5 * M_PI);
  EXPECT_DOUBLE_EQ(wrapRadians(1.5 * M_PI), -0.5 * M_PI);
  EXPECT_NEAR(wrapRadians(2.0 * M_PI + 0.25), 0.25, 1e-15);
}

// Single rotations by hand: about x by 20 deg is a roll of 20, about y by 30 a pitch of 30 (x turned down),
// about z by 90 a yaw of 90; the others stay 0.
TEST(StateEncoding, EulerZyxOfSingleRotations)
{
  const double deg = M_PI / 180.0;
  auto about = [](double ax, double ay, double az, double angle) {
    const double s = std::sin(angle / 2);
    return eulerZyx(ax * s, ay * s, az * s, std::cos(angle / 2));
  };
  const EulerZyx roll = about(1, 0, 0, 20 * deg), pitch = about(0, 1, 0, 30 * deg), yaw = about(0, 0, 1, 90 * deg);
  EXPECT_NEAR(roll.roll, 20 * deg, 1e-12);
  EXPECT_NEAR(roll.pitch, 0.0, 1e-12);
  EXPECT_NEAR(roll.yaw, 0.0, 1e-12);
  EXPECT_NEAR(pitch.pitch, 30 * deg, 1e-12);
  EXPECT_NEAR(pitch.roll, 0.0, 1e-12);
  EXPECT_NEAR(pitch.yaw, 0.0, 1e-12);
  EXPECT_NEAR(yaw.yaw, 90 * deg, 1e-12);
  EXPECT_NEAR(yaw.roll, 0.0, 1e-12);
  EXPECT_NEAR(yaw.pitch, 0.0, 1e-12);
}

TEST(StateEncoding, BetaUsesAtan2InAllQuadrants)
{
  // Goal straight ahead: beta 0.
  EXPECT_NEAR(computeBeta(0, 0, 0, 2, 0), 0.0, 1e-12);
  // Goal to the left (+y) with yaw 0: +90.
  EXPECT_NEAR(computeBeta(1, 1, 0, 1, 3), 90.0, 1e-12);
  // Third quadrant: theta = -135 deg (a bare arctan of dy/dx would give +45).
  EXPECT_NEAR(computeBeta(0, 0, 0, -1, -1), -135.0, 1e-12);
  // Second quadrant with a heading: theta = 135, yaw = 45 -> 90.
  EXPECT_NEAR(computeBeta(0, 0, 45 * kDeg, -1, 1), 90.0, 1e-12);
  // theta - yaw = 100 - (-90) = 190 wraps to -170.
  EXPECT_NEAR(computeBeta(0, 0, -90 * kDeg, std::cos(100 * kDeg), std::sin(100 * kDeg)), -170.0, 1e-9);
  // theta - yaw = -100 - 90 = -190 wraps to 170.
  EXPECT_NEAR(computeBeta(0, 0, 90 * kDeg, std::cos(-100 * kDeg), std::sin(-100 * kDeg)), 170.0, 1e-9);
}

TEST(StateEncoding, BetaToBinEq10)
{
  EXPECT_EQ(betaToBin(0.0), 60);
  EXPECT_EQ(betaToBin(1.5), 60);    // floor(60.5)
  EXPECT_EQ(betaToBin(-1.5), 59);   // floor(59.5)
  EXPECT_EQ(betaToBin(180.0), 120);
  EXPECT_EQ(betaToBin(-180.0), 0);
  // Bin edges every 3 degrees.
  EXPECT_EQ(betaToBin(3.0), 61);
  EXPECT_EQ(betaToBin(2.999), 60);
  EXPECT_EQ(betaToBin(-3.0), 59);
  EXPECT_EQ(betaToBin(-3.0001), 58);
  EXPECT_EQ(betaToBin(177.0), 119);
  EXPECT_EQ(betaToBin(179.99), 119);
  EXPECT_EQ(betaToBin(-177.0), 1);
  EXPECT_EQ(betaToBin(-179.99), 0);
  // Wrap-around: theta - yaw = 190 -> beta -170 -> floor(-56.67 + 60) = 3.
  EXPECT_EQ(betaToBin(wrapDegrees(190.0)), 3);
  // Outside [-180, 180] (not produced by computeBeta) clamps.
  EXPECT_EQ(betaToBin(200.0), 120);
  EXPECT_EQ(betaToBin(-200.0), 0);
  EXPECT_THROW(betaToBin(std::nan("")), std::invalid_argument);
}

TEST(StateEncoding, EveryBinIsReachable)
{
  std::vector<int> hits(kStateBins, 0);
  for (double beta = -180.0; beta <= 180.0; beta += 0.25)
    ++hits[betaToBin(beta)];
  for (int i = 0; i < kStateBins; ++i)
    EXPECT_GT(hits[i], 0) << "bin " << i;
}

TEST(StateEncoding, VectorEq11AtBetaZero)
{
  expectVector(encodeBin(betaToBin(0.0)), { { 58, 0.5f }, { 59, 0.75f }, { 60, 1.0f }, { 61, 0.75f }, { 62, 0.5f } });
}

TEST(StateEncoding, VectorEq11AtPlusMinus1p5)
{
  expectVector(encodeBin(betaToBin(1.5)), { { 58, 0.5f }, { 59, 0.75f }, { 60, 1.0f }, { 61, 0.75f }, { 62, 0.5f } });
  expectVector(encodeBin(betaToBin(-1.5)), { { 57, 0.5f }, { 58, 0.75f }, { 59, 1.0f }, { 60, 0.75f }, { 61, 0.5f } });
}

TEST(StateEncoding, VectorEq11DropsNeighboursOutsideTheRange)
{
  expectVector(encodeBin(betaToBin(180.0)), { { 118, 0.5f }, { 119, 0.75f }, { 120, 1.0f } });
  expectVector(encodeBin(betaToBin(-180.0)), { { 0, 1.0f }, { 1, 0.75f }, { 2, 0.5f } });
  expectVector(encodeBin(1), { { 0, 0.75f }, { 1, 1.0f }, { 2, 0.75f }, { 3, 0.5f } });
  expectVector(encodeBin(119), { { 117, 0.5f }, { 118, 0.75f }, { 119, 1.0f }, { 120, 0.75f } });
  expectVector(encodeBin(betaToBin(wrapDegrees(190.0))),
               { { 1, 0.5f }, { 2, 0.75f }, { 3, 1.0f }, { 4, 0.75f }, { 5, 0.5f } });
  EXPECT_THROW(encodeBin(-1), std::out_of_range);
  EXPECT_THROW(encodeBin(121), std::out_of_range);
}

TEST(StateEncoding, StateIsTheVectorReplicatedSixTimes)
{
  for (int bin : { 0, 1, 37, 60, 120 })
  {
    const auto v = encodeBin(bin);
    const auto s = encodeState(bin);
    ASSERT_EQ(s.size(), 6u * 121u);
    for (int r = 0; r < kStateRows; ++r)
      for (int j = 0; j < kStateBins; ++j)
        EXPECT_EQ(s[r * kStateBins + j], v[j]) << "row " << r << " column " << j;
    EXPECT_FLOAT_EQ(std::accumulate(s.begin(), s.end(), 0.0f),
                    6.0f * std::accumulate(v.begin(), v.end(), 0.0f));
  }
}

TEST(StateEncoding, RewardEq12)
{
  EXPECT_DOUBLE_EQ(stepReward(0.0), -1.0);
  EXPECT_DOUBLE_EQ(stepReward(20.0), -2.0);
  EXPECT_DOUBLE_EQ(stepReward(-20.0), -2.0);
  EXPECT_DOUBLE_EQ(stepReward(-90.0), -5.5);
  EXPECT_DOUBLE_EQ(stepReward(180.0), -10.0);
  EXPECT_DOUBLE_EQ(stepReward(1.5), -1.075);
  EXPECT_DOUBLE_EQ(stepReward(30.0, 10.0), -4.0);
}

}  // namespace
}  // namespace snake_ddqn
