// WallThrottle and RealTimePacer: the display's wall-time throttle and real-time pacing (no ROS needed).
#include <gtest/gtest.h>

#include "snake_ddqn/ros/real_time_pacer.h"
#include "snake_ddqn/ros/wall_throttle.h"

using snake_ddqn::RealTimePacer;
using snake_ddqn::WallThrottle;

TEST(WallThrottle, FiresAtMostAtItsRate)
{
  WallThrottle throttle(8.0);  // every 0.125 s (exact in binary)
  EXPECT_TRUE(throttle.ready(100.0));
  EXPECT_FALSE(throttle.ready(100.0625));
  EXPECT_FALSE(throttle.ready(100.124));
  EXPECT_TRUE(throttle.ready(100.125));
  EXPECT_FALSE(throttle.ready(100.1875));
  int fired = 0;
  for (int i = 0; i < 1000; ++i)  // 1 s of calls at 1 kHz
    fired += throttle.ready(101.0 + i * 0.001) ? 1 : 0;
  EXPECT_GE(fired, 7);
  EXPECT_LE(fired, 8);
}

TEST(WallThrottle, ForceFiresOnceRegardlessOfTime)
{
  WallThrottle throttle(1.0);
  EXPECT_TRUE(throttle.ready(5.0));
  EXPECT_FALSE(throttle.ready(5.1));
  throttle.force();
  EXPECT_TRUE(throttle.ready(5.2));
  EXPECT_FALSE(throttle.ready(5.3));
}

TEST(WallThrottle, RateZeroNeverFires)
{
  WallThrottle throttle(0.0);
  throttle.force();
  EXPECT_FALSE(throttle.ready(0.0));
  EXPECT_FALSE(throttle.ready(1e6));
  EXPECT_THROW(WallThrottle(-1.0), std::invalid_argument);
}

TEST(RealTimePacer, FactorZeroNeverWaits)
{
  RealTimePacer pacer(0.0);
  EXPECT_DOUBLE_EQ(pacer.advance(1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(pacer.advance(1.0, 0.0), 0.0);
}

TEST(RealTimePacer, RealTimeWaitsForTheSimulatedTime)
{
  RealTimePacer pacer(1.0);
  // 4 ms of simulation computed instantly at t = 10 s: wait 4 ms.
  EXPECT_NEAR(pacer.advance(0.004, 10.0), 0.004, 1e-12);
  // The caller slept: at 10.004 s the next 4 ms step computed in 1 ms wants 3 ms more.
  EXPECT_NEAR(pacer.advance(0.004, 10.005), 0.003, 1e-12);
}

TEST(RealTimePacer, FactorTwoRunsTwiceAsFast)
{
  RealTimePacer pacer(2.0);
  EXPECT_NEAR(pacer.advance(1.0, 0.0), 0.5, 1e-12);
}

TEST(RealTimePacer, DoesNotRaceToCatchUpAfterFallingBehind)
{
  RealTimePacer pacer(1.0);
  EXPECT_NEAR(pacer.advance(0.01, 0.0), 0.01, 1e-12);
  // A 5 s stall (e.g. a checkpoint write): no wait now, and the pacer starts again from here...
  EXPECT_DOUBLE_EQ(pacer.advance(0.01, 5.0), 0.0);
  // ...so the next step computed instantly waits its own 10 ms instead of running free for 5 s.
  EXPECT_NEAR(pacer.advance(0.01, 5.0), 0.01, 1e-12);
}

TEST(RealTimePacer, RestartForgetsHistory)
{
  RealTimePacer pacer(1.0);
  pacer.advance(1.0, 0.0);
  pacer.restart();
  EXPECT_NEAR(pacer.advance(0.5, 100.0), 0.5, 1e-12);
  EXPECT_THROW(RealTimePacer(-0.5), std::invalid_argument);
}
