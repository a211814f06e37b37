// The geometry of obstacle layouts: footprint distances, clearance over a path, the arena test and the
// reachability grid.
#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

namespace snake_ddqn
{
namespace
{
/// Slack of the inside-the-arena test [m]: a wall that ends exactly at the arena edge is inside.
constexpr double kEdgeSlack = 1e-9;
/// Most cells of the reachability grid (a 6 x 4 m arena at 0.05 m has 9,600).
constexpr double kMaxGridCells = 4e6;

double cross(const PlanePoint& o, const PlanePoint& a, const PlanePoint& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double pointSegmentDistance(const PlanePoint& p, const PlanePoint& a, const PlanePoint& b)
{
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  const double s = length2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

/// Distance between the segments a0-a1 and b0-b1 (either may be a point); 0 where they cross or touch.
double segmentDistance(const PlanePoint& a0, const PlanePoint& a1, const PlanePoint& b0, const PlanePoint& b1)
{
  const double d0 = cross(a0, a1, b0), d1 = cross(a0, a1, b1);
  const double d2 = cross(b0, b1, a0), d3 = cross(b0, b1, a1);
  if (((d0 > 0.0 && d1 < 0.0) || (d0 < 0.0 && d1 > 0.0)) && ((d2 > 0.0 && d3 < 0.0) || (d2 < 0.0 && d3 > 0.0)))
    return 0.0;
  // Otherwise the closest pair has an end point on one side (touching and collinear cases give 0 here).
  return std::min({ pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                    pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1) });
}

/// The footprint of an obstacle standing at `centre` (its heading's cosine and sine computed once: the grid
/// asks it about many cells).
class Footprint
{
public:
  Footprint(const Obstacle& o, const PlanePoint& centre)
    : centre_(centre)
    , cylinder_(o.shape == ObstacleShape::CYLINDER)
    , radius_(o.radius)
    , half_length_(0.5 * o.length)
    , half_width_(0.5 * o.width)
    , cos_(std::cos(o.yaw))
    , sin_(std::sin(o.yaw))
  {
  }

  /// Distance from `p`; 0 inside.
  double distance(const PlanePoint& p) const
  {
    if (cylinder_)
      return std::max(std::hypot(p.x - centre_.x, p.y - centre_.y) - radius_, 0.0);
    const PlanePoint q = local(p);
    return std::hypot(std::max(std::fabs(q.x) - half_length_, 0.0), std::max(std::fabs(q.y) - half_width_, 0.0));
  }

  /// Distance from the segment a-b; 0 where they overlap.
  double distanceToSegment(const PlanePoint& a, const PlanePoint& b) const
  {
    if (cylinder_)
      return std::max(pointSegmentDistance(centre_, a, b) - radius_, 0.0);
    if (distance(a) <= 0.0 || distance(b) <= 0.0)
      return 0.0;
    // Outside with both ends: the closest points are on the box's edges (0 where a-b crosses one).
    const PlanePoint la = local(a), lb = local(b);
    const double hx = half_length_, hy = half_width_;
    const PlanePoint corners[] = { { -hx, -hy }, { hx, -hy }, { hx, hy }, { -hx, hy } };
    double best = segmentDistance(la, lb, corners[3], corners[0]);
    for (int i = 0; i < 3; ++i)
      best = std::min(best, segmentDistance(la, lb, corners[i], corners[i + 1]));
    return best;
  }

private:
  /// `p` in the box's frame: x along its length.
  PlanePoint local(const PlanePoint& p) const
  {
    const double dx = p.x - centre_.x, dy = p.y - centre_.y;
    return { cos_ * dx + sin_ * dy, -sin_ * dx + cos_ * dy };
  }

  PlanePoint centre_;
  bool cylinder_;
  double radius_, half_length_, half_width_;
  double cos_, sin_;
};

/// Whether the box of half sides (ex, ey) about `centre` lies inside the arena.
bool extentInside(const PlanePoint& centre, double ex, double ey, const ArenaBox& arena)
{
  return std::fabs(centre.x) + ex <= arena.half_x + kEdgeSlack && std::fabs(centre.y) + ey <= arena.half_y + kEdgeSlack;
}
}  // namespace

PlanePoint startTail(const StartPose& start, double body_length)
{
  return { start.x - body_length * std::cos(start.yaw), start.y - body_length * std::sin(start.yaw) };
}

double footprintDistance(const Obstacle& obstacle, double t, const PlanePoint& p)
{
  return Footprint(obstacle, obstaclePositionAt(obstacle, t)).distance(p);
}

double pathClearance(const Obstacle& o, const PlanePoint& a, const PlanePoint& b)
{
  const double bounding = obstacleBoundingRadius(o);
  switch (o.motion)
  {
    case ObstacleMotion::SEGMENT:
      return std::max(segmentDistance({ o.x, o.y }, { o.to_x, o.to_y }, a, b) - bounding, 0.0);
    case ObstacleMotion::CIRCLE:
    {
      // The distances from the circle's centre to the points of a-b fill [near, far]; the circle of radius r
      // meets a-b when r is in that interval.
      const PlanePoint centre{ o.centre_x, o.centre_y };
      const double r = std::hypot(o.x - o.centre_x, o.y - o.centre_y);
      const double near = pointSegmentDistance(centre, a, b);
      const double far =
          std::max(std::hypot(a.x - centre.x, a.y - centre.y), std::hypot(b.x - centre.x, b.y - centre.y));
      const double gap = r < near ? near - r : (r > far ? r - far : 0.0);
      return std::max(gap - bounding, 0.0);
    }
    case ObstacleMotion::STATIC:
      break;
  }
  return Footprint(o, { o.x, o.y }).distanceToSegment(a, b);
}

bool insideArena(const Obstacle& o, const ArenaBox& arena)
{
  const double bounding = obstacleBoundingRadius(o);
  switch (o.motion)
  {
    case ObstacleMotion::SEGMENT:
      return extentInside({ o.x, o.y }, bounding, bounding, arena) &&
             extentInside({ o.to_x, o.to_y }, bounding, bounding, arena);
    case ObstacleMotion::CIRCLE:
    {
      const double reach = std::hypot(o.x - o.centre_x, o.y - o.centre_y) + bounding;
      return extentInside({ o.centre_x, o.centre_y }, reach, reach, arena);
    }
    case ObstacleMotion::STATIC:
      break;
  }
  if (o.shape == ObstacleShape::CYLINDER)
    return extentInside({ o.x, o.y }, o.radius, o.radius, arena);
  const double c = std::fabs(std::cos(o.yaw)), s = std::fabs(std::sin(o.yaw));
  return extentInside({ o.x, o.y }, 0.5 * (c * o.length + s * o.width), 0.5 * (s * o.length + c * o.width), arena);
}

bool goalReachable(const std::vector<Obstacle>& obstacles, const ArenaBox& arena, const StartPose& start,
                   const PlanePoint& goal, double goal_radius, double inflate, double cell)
{
  if (!(cell > 0.0) || !(arena.half_x > 0.0) || !(arena.half_y > 0.0) || !(inflate >= 0.0) || !(goal_radius >= 0.0))
    throw std::invalid_argument("goalReachable: cell, arena and goal radius must be positive, inflate >= 0");
  // Cells tile the arena exactly: side at most `cell`.
  const double cells_x = std::ceil(2.0 * arena.half_x / cell - 1e-9);
  const double cells_y = std::ceil(2.0 * arena.half_y / cell - 1e-9);
  if (cells_x * cells_y > kMaxGridCells)
    throw std::invalid_argument("goalReachable: more than 4e6 grid cells: expected a coarser cell");
  const int nx = static_cast<int>(cells_x), ny = static_cast<int>(cells_y);
  const double dx = 2.0 * arena.half_x / nx, dy = 2.0 * arena.half_y / ny;
  const auto centre = [&](int i, int j) {
    return PlanePoint{ -arena.half_x + (i + 0.5) * dx, -arena.half_y + (j + 0.5) * dy };
  };
  std::vector<char> blocked(static_cast<std::size_t>(nx) * ny, 0);
  for (const Obstacle& o : obstacles)
  {
    // Only the cells near its bounding circle can be within `inflate` of it.
    const PlanePoint at = obstaclePositionAt(o, 0.0);
    const Footprint footprint(o, at);
    const double reach = obstacleBoundingRadius(o) + inflate;
    const int i0 = std::max(0, static_cast<int>(std::floor((at.x - reach + arena.half_x) / dx)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((at.x + reach + arena.half_x) / dx)));
    const int j0 = std::max(0, static_cast<int>(std::floor((at.y - reach + arena.half_y) / dy)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((at.y + reach + arena.half_y) / dy)));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        if (footprint.distance(centre(i, j)) < inflate)
          blocked[static_cast<std::size_t>(j) * nx + i] = 1;
  }
  if (std::fabs(start.x) > arena.half_x || std::fabs(start.y) > arena.half_y)
    return false;
  const int si = std::min(nx - 1, static_cast<int>((start.x + arena.half_x) / dx));
  const int sj = std::min(ny - 1, static_cast<int>((start.y + arena.half_y) / dy));
  if (blocked[static_cast<std::size_t>(sj) * nx + si])
    return false;
  if (std::hypot(start.x - goal.x, start.y - goal.y) <= goal_radius)
    return true;
  // The goal's own cell counts too (a goal radius below the cell's size).
  const int gi = static_cast<int>(std::floor((goal.x + arena.half_x) / dx));
  const int gj = static_cast<int>(std::floor((goal.y + arena.half_y) / dy));
  // Breadth-first over the free cells; `blocked` doubles as the visited mark.
  std::deque<std::pair<int, int>> frontier{ { si, sj } };
  blocked[static_cast<std::size_t>(sj) * nx + si] = 1;
  while (!frontier.empty())
  {
    const auto [i, j] = frontier.front();
    frontier.pop_front();
    const PlanePoint here = centre(i, j);
    if ((i == gi && j == gj) || std::hypot(here.x - goal.x, here.y - goal.y) <= goal_radius)
      return true;
    const std::pair<int, int> next[] = { { i + 1, j }, { i - 1, j }, { i, j + 1 }, { i, j - 1 } };
    for (const auto& [ni, nj] : next)
    {
      if (ni < 0 || nj < 0 || ni >= nx || nj >= ny)
        continue;
      char& mark = blocked[static_cast<std::size_t>(nj) * nx + ni];
      if (mark)
        continue;
      mark = 1;
      frontier.emplace_back(ni, nj);
    }
  }
  return false;
}

}  // namespace snake_ddqn
