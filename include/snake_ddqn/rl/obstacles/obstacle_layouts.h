// Obstacle layouts of the obstacle task: which obstacles an episode has. Random layouts drawn from the episode's
// seed (count, shapes, sizes, moving share, clearance around the start and the goal) and named fixed maps with
// their own start and goal, loaded from config/obstacles.yaml or a user's file of the same layout; a check on a
// coarse grid that the goal stays reachable for the snake's width.
#ifndef SNAKE_DDQN_RL_OBSTACLE_LAYOUTS_H
#define SNAKE_DDQN_RL_OBSTACLE_LAYOUTS_H

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/sim/obstacle.h"

namespace snake_ddqn
{
/// The arena [-half_x, half_x] x [-half_y, half_y] (TaskConfig: arena_length / 2, arena_width / 2).
struct ArenaBox
{
  double half_x = 3.0;  ///< [m]
  double half_y = 2.0;  ///< [m]
};

/// Where the snake starts: its head at (x, y), heading yaw; the body lies straight behind it along -yaw.
struct StartPose
{
  double x = 0.0;    ///< [m]
  double y = 0.0;    ///< [m]
  double yaw = 0.0;  ///< [rad]
};

/// Uniform in [min, max] (min == max: that value).
struct ValueRange
{
  double min = 0.0;
  double max = 0.0;
};

/// A random layout: `count` obstacles, the last `moving` of them moving, drawn from the episode's seed.
struct RandomLayout
{
  int count = 6;
  std::vector<ObstacleShape> shapes = { ObstacleShape::BOX, ObstacleShape::CYLINDER };  ///< drawn uniformly
  ValueRange box_side = { 0.2, 0.5 };         ///< BOX: length and width, each drawn on its own [m]
  /// BOX: its length (along its yaw) from this range instead of box_side, which then gives its width only:
  /// planks and wall pieces, which a policy must go around the end of [m].
  std::optional<ValueRange> box_length;
  /// The range a box's length is drawn from: box_length when given, else box_side.
  const ValueRange& boxLengthRange() const { return box_length ? *box_length : box_side; }
  ValueRange cylinder_radius = { 0.1, 0.25 };  ///< [m]
  double height = 0.3;                        ///< [m]
  int moving = 0;                             ///< how many of `count` move, <= count
  std::vector<ObstacleMotion> motions = { ObstacleMotion::SEGMENT, ObstacleMotion::CIRCLE };  ///< drawn uniformly
  ValueRange speed = { 0.05, 0.15 };       ///< along the path [m/s]
  ValueRange path_length = { 0.5, 1.5 };   ///< SEGMENT: its length; CIRCLE: its radius [m]
  /// No footprint (anywhere on its path, for a moving one) within this of the goal point or of the snake's
  /// start body [m].
  double clearance = 0.5;
  /// How many of the static obstacles (the first ones drawn) stand across the straight line from the start's
  /// head to the goal: the centre on that line, at most `line_offset` [m] to either side of it. Uniform
  /// placement rarely blocks the line (a goal-seeking heuristic then meets few obstacles); these do, unless
  /// the line has no room for one (short, or over the start body; then it is placed anywhere).
  int on_line = 0;
  double line_offset = 0.2;  ///< [m]

  /// Throws ConfigError "key '<key>': value '<v>' is invalid: expected ..." (no source prefix) for a rule
  /// between fields the reader cannot check alone: moving > count, on_line > count - moving, no shape, no
  /// motion with moving obstacles.
  void validate() const;
};

/// A fixed map: its own obstacles, start and goal (the task's random start and goal are not used).
struct FixedMap
{
  StartPose start;
  PlanePoint goal;
  std::vector<Obstacle> obstacles;
};

/// Random layouts of which each episode draws one (layoutMemberIndex): a training that meets several kinds of
/// obstacle field, e.g. long walls and narrow lanes, in one run.
struct LayoutMixture
{
  std::vector<std::string> names;     ///< the members' layout names, each once, in the file's order
  std::vector<RandomLayout> members;  ///< their random layouts, as named
};

/// One named layout of a layouts file.
struct ObstacleLayout
{
  std::string name;
  std::string context;  ///< where it came from, e.g. "config/obstacles.yaml: layouts: wall_gap" (for errors)
  std::variant<RandomLayout, FixedMap, LayoutMixture> spec;

  const RandomLayout* random() const { return std::get_if<RandomLayout>(&spec); }
  const FixedMap* map() const { return std::get_if<FixedMap>(&spec); }
  const LayoutMixture* mixture() const { return std::get_if<LayoutMixture>(&spec); }
};

/// The grid of goalReachable and of the redraw of blocked random layouts.
struct ReachabilityGrid
{
  double goal_radius = 1.0;  ///< reached within this of the goal (TaskConfig::goal_radius) [m]
  double inflate = 0.15;     ///< obstacles grown by the snake's half width and its gait's sway [m]
  double cell = 0.05;        ///< side of a grid cell [m]
};

/// All layouts of a file by name: {layouts: {<name>: {random: {...}} | {map: {...}} | {mixture: [...]}, ...}}.
/// A mixture lists random layouts of the same file by name ([name, ...]), or holds them
/// ({name: {random: {...}}, ...}: the form obstacleLayoutToYaml writes, a record that stands alone).
class ObstacleLayoutLibrary
{
public:
  /// Throws ConfigError naming the source, the key, the value and what was expected for malformed input,
  /// unknown keys (with a "did you mean"), a size that is not positive, min > max, moving > count, a map
  /// obstacle that is not valid (validateObstacle) or that covers the map's start or goal, no layouts; a
  /// mixture that is empty, names a layout twice, or names one that is unknown or not a random layout.
  static ObstacleLayoutLibrary fromYaml(const YAML::Node& root, const std::string& source);
  static ObstacleLayoutLibrary load(const std::string& path);

  /// Throws ConfigError listing (at most kMaxListedNames of) the known names when `name` is unknown.
  const ObstacleLayout& get(const std::string& name) const;
  std::vector<std::string> names() const;  ///< in file order

private:
  std::map<std::string, ObstacleLayout> layouts_;
  std::vector<std::string> order_;
  std::string source_;
};

/// A layout's entry in the layouts file's form ({random: {...}} or {map: {...}}), every value in effect: what
/// ObstacleLayoutLibrary::fromYaml reads back to the same layout (a run's record of its obstacles).
YAML::Node obstacleLayoutToYaml(const ObstacleLayout& layout);
/// One obstacle as a map's obstacles list holds it (every field by name).
YAML::Node obstacleToYaml(const Obstacle& obstacle);

/// The checks that need the task's arena and snake, once before the layout is used; throws ConfigError
/// (prefixed with layout.context) naming the key. A random layout: a clearance that no point of the arena
/// can keep from the goal, an obstacle (at the largest sizes, with its path) that does not fit into the arena.
/// A map: start (the whole body of `body_length` [m]) or goal outside the arena, an obstacle outside the arena,
/// the start body or the goal inside an obstacle, no path to the goal on `grid` (goalReachable). A mixture:
/// each member as a random layout (the context names it).
void checkLayout(const ObstacleLayout& layout, const ArenaBox& arena, double body_length,
                 const ReachabilityGrid& grid);

/// The obstacles of the episode with seed `episode_seed` for a snake starting at `start` (body of
/// `body_length` [m] behind the head) that must reach `goal`. A map: its obstacles (use its own start and
/// goal). A mixture: those its member layoutMemberIndex(episode_seed, ...) alone would give for this episode.
/// A random layout: drawn by drawRandomObstacles from layoutAttemptSeed(episode_seed, 0), 1, ...
/// until a draw places every obstacle and leaves the goal reachable on `grid`; deterministic: the same
/// arguments give the same obstacles. Throws ConfigError naming layout.context and key 'clearance' after
/// kMaxUnplacedDraws draws that did not place every obstacle, or 'count' when kMaxLayoutAttempts draws gave
/// no reachable layout.
std::vector<Obstacle> drawLayout(const ObstacleLayout& layout, const ArenaBox& arena, const StartPose& start,
                                 const PlanePoint& goal, double body_length, std::uint64_t episode_seed,
                                 const ReachabilityGrid& grid = {});

/// Four static walls just outside the arena's edge, `thickness` [m] thick and `height` [m] high, meeting at
/// the corners: what keeps the snake of the obstacle task inside the arena.
std::vector<Obstacle> arenaWalls(const ArenaBox& arena, double thickness = 0.1, double height = 0.3);

/// Draws of a random layout drawLayout tries before it gives up.
constexpr int kMaxLayoutAttempts = 100;
/// Draws that do not place every obstacle before drawLayout gives up: the clearance leaves too little room.
constexpr int kMaxUnplacedDraws = 10;
/// Positions one obstacle of a draw tries before the draw fails.
constexpr int kMaxPlacementTries = 500;

/// Which of a mixture's `members` (> 0) the episode with seed `episode_seed` draws its obstacles from: uniform,
/// from a generator stream of the episode seed's own (the start, goal, terrain and obstacle draws do not move it).
std::size_t layoutMemberIndex(std::uint64_t episode_seed, std::size_t members);

/// The seed of attempt `attempt` (0, 1, ...) of the layout of episode `episode_seed`: a generator stream of its
/// own, so that the task's start, goal and terrain draws do not move it.
std::uint64_t layoutAttemptSeed(std::uint64_t episode_seed, int attempt);

/// One draw of `random` from `attempt_seed`, without the reachability check: the static obstacles first, then
/// the moving ones (so the same static spec gives the same static obstacles with or without moving ones); each
/// one's shape, size, motion, speed and path length, then positions (the first `on_line` ones near the line from
/// the head to the goal for half of the tries, the others anywhere) until it is inside the arena and at least
/// `clearance` from the goal and the start body over its whole path. std::nullopt when an obstacle finds no
/// position in kMaxPlacementTries.
std::optional<std::vector<Obstacle>> drawRandomObstacles(const RandomLayout& random, const ArenaBox& arena,
                                                         const StartPose& start, const PlanePoint& goal,
                                                         double body_length, std::uint64_t attempt_seed);

/// Whether the snake's head can get from `start` to within `goal_radius` of `goal`: a breadth-first search over
/// the 4-neighbours of the arena's cells of side `cell` whose centres are at least `inflate` from every
/// obstacle's footprint. Static obstacles where they stand, moving ones where they are at time 0: one that
/// sits in the only gap at time 0 fails the check although it moves on, one that closes a gap later passes
/// it. Paths that leave the arena do not count. Sizes [m].
bool goalReachable(const std::vector<Obstacle>& obstacles, const ArenaBox& arena, const StartPose& start,
                   const PlanePoint& goal, double goal_radius, double inflate, double cell);

/// Distance from the point `p` to the footprint of `obstacle` where it is at time `t` [s]; 0 inside [m].
double footprintDistance(const Obstacle& obstacle, double t, const PlanePoint& p);

/// The smallest distance [m] between the footprint of `obstacle` anywhere on its path and the segment from `a`
/// to `b` (a == b: a point); 0 where they overlap. A static obstacle's exact footprint; a moving one's bounding
/// circle (obstacleBoundingRadius) along its path, so never more than the true distance.
double pathClearance(const Obstacle& obstacle, const PlanePoint& a, const PlanePoint& b);

/// Whether the footprint of `obstacle` lies inside `arena` over its whole path (exact for a static one; the
/// bounding circle along the path of a moving one).
bool insideArena(const Obstacle& obstacle, const ArenaBox& arena);

/// The far end of the start body: `body_length` [m] behind the head along -yaw.
PlanePoint startTail(const StartPose& start, double body_length);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_OBSTACLE_LAYOUTS_H
