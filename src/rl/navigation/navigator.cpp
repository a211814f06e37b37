#include "snake_ddqn/rl/navigation/navigator.h"

#include <cmath>
#include <limits>

namespace snake_ddqn
{
Navigator::Navigator(const NavigationConfig& config, const RangeSensorConfig& sensor, double sensor_offset)
  : config_(config), grid_(config.mapping, sensor, sensor_offset), planner_(config.planner)
{
  config_.following.validate();
}

void Navigator::reset(const HeadPose& head, const std::vector<double>& ranges, const PlanePoint& goal)
{
  goal_ = goal;
  counts_ = NavigationCounts();
  actions_without_progress_ = 0;
  recovery_left_ = 0;
  grid_.reset();
  grid_.update(head, ranges);
  search(head);
  followPlan(head);
}

void Navigator::update(const HeadPose& head, const std::vector<double>& ranges)
{
  grid_.update(head, ranges);
  if (recovery_left_ > 0)
  {
    // The recovery steers to its side for recovery_actions actions (the one that started it included).
    --recovery_left_;
    if (recovery_left_ > 0)
    {
      local_goal_ = recoveryPoint(head);
      return;
    }
    search(head);
  }
  else
  {
    double off_plan = 0.0;
    wayLeft(head, &off_plan);
    const double moved = std::hypot(head.x - searched_from_.x, head.y - searched_from_.y);
    const bool away = !route().empty() ? off_plan > config_.following.replan_distance
                                       : moved > config_.following.replan_distance;
    if (away || grid_.occupiedRevision() != planned_revision_)
      search(head);
  }
  if (!startRecovery(head, ranges))
    followPlan(head);
}

void Navigator::search(const HeadPose& head)
{
  plan_ = planner_.plan(grid_, head, goal_);
  ++counts_.plans;
  planned_revision_ = grid_.occupiedRevision();
  searched_from_ = head;
  // The way left from each pose: back from the plan's end, which lies within goal_tolerance of the goal.
  const std::vector<PathPose>& poses = route();
  remaining_.assign(poses.size(), 0.0);
  if (!poses.empty())
  {
    const PathPose& end = poses.back();
    remaining_.back() = std::hypot(goal_.x - end.x, goal_.y - end.y);
    for (std::size_t i = poses.size() - 1; i-- > 0;)
      remaining_[i] = remaining_[i + 1] + std::hypot(poses[i + 1].x - poses[i].x, poses[i + 1].y - poses[i].y);
  }
  // The best is taken afresh at each search. The map changes at almost every action, and so is the plan
  // searched: a snake slower than min_progress an action (mud) recovers every 13 actions. Keeping the best over
  // searches was measured worse (docs/results/navigation): those periodic turns break the loops the local
  // planners fall into where the way round needs a tight turn, and lead the baselines out of dead ends.
  best_way_left_ = wayLeft(head, nullptr);
}

double Navigator::wayLeft(const HeadPose& head, double* off_plan) const
{
  const std::vector<PathPose>& poses = route();
  if (poses.empty())
  {
    if (off_plan)
      *off_plan = 0.0;
    return std::hypot(goal_.x - head.x, goal_.y - head.y);
  }
  // The pose nearest the head (the first of equal distance, as lookaheadPoint takes it).
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    const double d = std::hypot(poses[i].x - head.x, poses[i].y - head.y);
    if (d < nearest)
    {
      nearest = d;
      at = i;
    }
  }
  if (off_plan)
    *off_plan = nearest;
  return remaining_[at];
}

PlanePoint Navigator::recoveryPoint(const HeadPose& head) const
{
  const double turn = recovery_side_ * M_PI / 2;
  const double reach = config_.planner.lookahead;
  return PlanePoint{ head.x + reach * std::cos(head.yaw + turn), head.y + reach * std::sin(head.yaw + turn) };
}

bool Navigator::startRecovery(const HeadPose& head, const std::vector<double>& ranges)
{
  const double way_left = wayLeft(head, nullptr);
  if (way_left < best_way_left_ - config_.following.min_progress)
  {
    best_way_left_ = way_left;
    actions_without_progress_ = 0;
    return false;
  }
  if (++actions_without_progress_ < config_.following.no_progress_actions)
    return false;
  // Turn away to the side with more room: the sum of the ranges of each half of the fan (nothing seen counts
  // as range_max; the middle ray of an odd fan belongs to neither half).
  const RangeSensorConfig& sensor = grid_.sensor();
  double right = 0.0, left = 0.0;
  for (int i = 0; i < sensor.rays; ++i)
  {
    const double r = ranges[static_cast<std::size_t>(i)];
    const double seen = r >= 0.0 && r < sensor.range_max ? r : sensor.range_max;
    if (2 * i < sensor.rays - 1)
      right += seen;
    else if (2 * i > sensor.rays - 1)
      left += seen;
  }
  recovery_side_ = right > left ? -1 : 1;
  recovery_left_ = config_.following.recovery_actions;
  actions_without_progress_ = 0;
  ++counts_.recoveries;
  local_goal_ = recoveryPoint(head);
  return true;
}

void Navigator::followPlan(const HeadPose& head)
{
  if (!route().empty())
  {
    local_goal_ = lookaheadPoint(route(), PlanePoint{ head.x, head.y }, config_.planner.lookahead);
    if (!plan_.found())
      ++counts_.grid_path_actions;
  }
  else
  {
    local_goal_ = goal_;
    ++counts_.fallback_actions;
  }
}

}  // namespace snake_ddqn
