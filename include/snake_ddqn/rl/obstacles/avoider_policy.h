// The reactive baseline of the obstacle task: the goal-seeking heuristic, steered towards the free bearing
// nearest to the goal's instead of the goal's itself, on the same range sensor the learned policy sees.
#ifndef SNAKE_DDQN_RL_AVOIDER_POLICY_H
#define SNAKE_DDQN_RL_AVOIDER_POLICY_H

#include <string>

#include "snake_ddqn/rl/task/evaluator.h"

namespace snake_ddqn
{
/// A ray is free when it sees nothing nearer than min(clearance, the goal's distance); a bearing (a ray's) is
/// free when every ray within half_width of it is free, so that the snake's body fits through. The policy
/// takes the free bearing nearest to beta (ties: the lower bearing) and steers to it like HeuristicPolicy:
/// left serpentine above +threshold, right below -threshold, else rectilinear. With no free bearing it turns
/// towards the side (left or right of the heading) whose rays see farther in sum; without a range reading
/// (EnvironmentInfo::ranges: no obstacles) it is the heuristic.
class ReactiveAvoiderPolicy : public Policy
{
public:
  static constexpr double kDefaultClearance = 0.6;     ///< [m]: a body length and a half of room
  static constexpr double kDefaultHalfWidthDeg = 12.0; ///< [deg]: +-0.13 m at the clearance, the body's sway
  /// Throws ConfigError for a threshold outside [0, 180], a clearance that is not positive or a half width
  /// outside [0, 180).
  ReactiveAvoiderPolicy(double threshold_deg = HeuristicPolicy::kDefaultThresholdDeg,
                        double clearance = kDefaultClearance, double half_width_deg = kDefaultHalfWidthDeg);
  int selectAction(const Observation& observation, const EnvironmentInfo& info) override;
  std::string name() const override { return "avoider"; }

  /// The bearing it steers to [deg] relative to the heading, in [-180, 180], for `beta_deg` and `reading`
  /// with the goal `goal_distance` [m] away; NaN when no bearing is free.
  double targetBearing(double beta_deg, const RangeReading& reading, double goal_distance) const;

private:
  HeuristicPolicy steer_;
  double clearance_;
  double half_width_deg_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_AVOIDER_POLICY_H
