#include "snake_ddqn/ros/wall_throttle.h"

#include <stdexcept>
#include <string>

namespace snake_ddqn
{
WallThrottle::WallThrottle(double rate_hz) : rate_hz_(rate_hz), period_s_(rate_hz > 0.0 ? 1.0 / rate_hz : 0.0)
{
  if (!(rate_hz >= 0.0))
    throw std::invalid_argument("WallThrottle: rate " + std::to_string(rate_hz) + " Hz is negative");
}

bool WallThrottle::ready(double now_s)
{
  if (rate_hz_ <= 0.0)
    return false;
  if (fired_ && !forced_ && now_s - last_s_ < period_s_)
    return false;
  last_s_ = now_s;
  fired_ = true;
  forced_ = false;
  return true;
}

}  // namespace snake_ddqn
