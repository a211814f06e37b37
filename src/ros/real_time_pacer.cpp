#include "snake_ddqn/ros/real_time_pacer.h"

#include <stdexcept>
#include <string>

namespace snake_ddqn
{
namespace
{
/// Falling behind by more than this [s] of wall time re-anchors the pacer at the present.
constexpr double kMaxLagS = 0.25;
}  // namespace

RealTimePacer::RealTimePacer(double real_time_factor) : factor_(real_time_factor)
{
  if (!(real_time_factor >= 0.0))
    throw std::invalid_argument("RealTimePacer: factor " + std::to_string(real_time_factor) + " is negative");
}

double RealTimePacer::advance(double sim_dt_s, double now_s)
{
  if (factor_ <= 0.0)
    return 0.0;
  if (!started_)
  {
    started_ = true;
    wall_origin_s_ = now_s;
    sim_s_ = 0.0;
  }
  sim_s_ += sim_dt_s;
  const double due_s = wall_origin_s_ + sim_s_ / factor_;  // wall time at which this sim time is reached
  if (due_s >= now_s)
    return due_s - now_s;
  if (now_s - due_s > kMaxLagS)
  {
    // Too slow for this factor: start again from now instead of racing to catch up.
    wall_origin_s_ = now_s;
    sim_s_ = 0.0;
  }
  return 0.0;
}

}  // namespace snake_ddqn
