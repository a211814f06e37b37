#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "snake_ddqn/common/config_fields.h"
#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
namespace
{
/// The generator stream of an episode seed that draws the obstacles (the terrain draws from stream 1, the
/// task's start and goal from the seed itself).
constexpr std::uint64_t kLayoutStream = 2;
/// The stream that picks a mixture's member (a map's jitter takes 3, the detections' drops 4).
constexpr std::uint64_t kLayoutMemberStream = 5;
/// Most obstacles of a random layout (each draw tests every cell near each obstacle).
constexpr int kMaxObstacles = 200;
/// Largest size, path length, clearance [m] and speed [m/s] a layout may name: far beyond any arena.
constexpr double kMaxSize = 100.0;
constexpr double kMaxSpeed = 10.0;
/// Smallest size or speed of a random range [m], [m/s]: a positive value.
constexpr double kMinPositive = 1e-3;
/// Coordinates of a map [m].
constexpr double kMaxCoordinate = 1000.0;

const std::vector<std::string> kShapeNames = { "box", "cylinder" };
const std::vector<std::string> kMotionNames = { "static", "segment", "circle" };
const std::vector<std::string> kMovingMotionNames = { "segment", "circle" };

ObstacleShape shapeNamed(const std::string& name)
{
  return name == "cylinder" ? ObstacleShape::CYLINDER : ObstacleShape::BOX;
}

ObstacleMotion motionNamed(const std::string& name)
{
  if (name == "segment")
    return ObstacleMotion::SEGMENT;
  return name == "circle" ? ObstacleMotion::CIRCLE : ObstacleMotion::STATIC;
}

[[noreturn]] void fail(const std::string& context, const std::string& key, const std::string& value,
                       const std::string& expected)
{
  throw ConfigError(context + ": key '" + key + "': value '" + value + "' is invalid: expected " + expected);
}

std::string pointText(double x, double y)
{
  return "{x: " + doubleToYamlText(x) + ", y: " + doubleToYamlText(y) + "}";
}

// ---- reading -------------------------------------------------------------------------------------------

/// Every Obstacle field by name; sizes are checked positive by validateObstacle.
const FieldTable<Obstacle>& obstacleFields()
{
  using O = Obstacle;
  static const NamedMember<O> shape{ [](const O& o) { return std::string(obstacleShapeName(o.shape)); },
                                     [](O& o, const std::string& name) { o.shape = shapeNamed(name); } };
  static const NamedMember<O> motion{ [](const O& o) { return std::string(obstacleMotionName(o.motion)); },
                                      [](O& o, const std::string& name) { o.motion = motionNamed(name); } };
  static const FieldTable<O> table = {
    field("shape", shape, kShapeNames, "box or cylinder"),
    field("x", &O::x, -kMaxCoordinate, kMaxCoordinate, "m", "centre at time 0"),
    field("y", &O::y, -kMaxCoordinate, kMaxCoordinate, "m", "centre at time 0"),
    field("yaw", &O::yaw, -2.0 * M_PI, 2.0 * M_PI, "rad", "box: heading of its length"),
    field("length", &O::length, 0.0, kMaxSize, "m", "box: side along its heading"),
    field("width", &O::width, 0.0, kMaxSize, "m", "box: side across its heading"),
    field("radius", &O::radius, 0.0, kMaxSize, "m", "cylinder"),
    field("height", &O::height, 0.0, kMaxSize, "m", "above the ground"),
    field("motion", motion, kMotionNames, "static, segment (back and forth) or circle (counter-clockwise)"),
    field("to_x", &O::to_x, -kMaxCoordinate, kMaxCoordinate, "m", "segment: the far end"),
    field("to_y", &O::to_y, -kMaxCoordinate, kMaxCoordinate, "m", "segment: the far end"),
    field("centre_x", &O::centre_x, -kMaxCoordinate, kMaxCoordinate, "m", "circle: its centre"),
    field("centre_y", &O::centre_y, -kMaxCoordinate, kMaxCoordinate, "m", "circle: its centre"),
    field("speed", &O::speed, 0.0, kMaxSpeed, "m/s", "along its path"),
  };
  return table;
}

/// [min, max] with lo <= min <= max <= hi.
ValueRange readRange(ConfigReader& reader, const std::string& key, const ValueRange& default_value, double lo,
                     double hi, const std::string& unit)
{
  const std::vector<double> bounds =
      reader.getDoubleList(key, { default_value.min, default_value.max }, -kMaxCoordinate, kMaxCoordinate, 2);
  if (!(lo <= bounds[0] && bounds[0] <= bounds[1] && bounds[1] <= hi))
    reader.fail(key, "[" + doubleToYamlText(bounds[0]) + ", " + doubleToYamlText(bounds[1]) + "]",
                "[min, max] with " + doubleToYamlText(lo) + " <= min <= max <= " + doubleToYamlText(hi) + " [" +
                    unit + "]");
  return { bounds[0], bounds[1] };
}

/// A list of names out of `allowed`, as the enums they name.
template <class E>
std::vector<E> readNamedList(ConfigReader& reader, const std::string& key, const std::vector<E>& default_value,
                             const std::vector<std::string>& allowed, const char* (*name_of)(E),
                             E (*named)(const std::string&))
{
  std::vector<std::string> names;
  for (const E value : default_value)
    names.push_back(name_of(value));
  std::vector<E> values;
  for (const std::string& name : reader.getStringList(key, names, allowed))
    values.push_back(named(name));
  return values;
}

RandomLayout randomFromYaml(ConfigReader reader)
{
  RandomLayout r;
  r.count = reader.getInt("count", r.count, 0, kMaxObstacles);
  r.shapes = readNamedList(reader, "shapes", r.shapes, kShapeNames, obstacleShapeName, shapeNamed);
  r.box_side = readRange(reader, "box_side", r.box_side, kMinPositive, kMaxSize, "m");
  if (reader.has("box_length"))
    r.box_length = readRange(reader, "box_length", r.box_side, kMinPositive, kMaxSize, "m");
  r.cylinder_radius = readRange(reader, "cylinder_radius", r.cylinder_radius, kMinPositive, kMaxSize, "m");
  r.height = reader.getDouble("height", r.height, kMinPositive, kMaxSize);
  r.moving = reader.getInt("moving", r.moving, 0, kMaxObstacles);
  r.motions = readNamedList(reader, "motions", r.motions, kMovingMotionNames, obstacleMotionName, motionNamed);
  r.speed = readRange(reader, "speed", r.speed, kMinPositive, kMaxSpeed, "m/s");
  r.path_length = readRange(reader, "path_length", r.path_length, kMinPositive, kMaxSize, "m");
  r.clearance = reader.getDouble("clearance", r.clearance, 0.0, kMaxSize);
  r.on_line = reader.getInt("on_line", r.on_line, 0, kMaxObstacles);
  r.line_offset = reader.getDouble("line_offset", r.line_offset, 0.0, kMaxSize);
  reader.finish();
  validateFrom(reader.context(), r);
  return r;
}

PlanePoint pointFromYaml(ConfigReader& parent, const std::string& key, double* yaw)
{
  if (!parent.has(key))
    parent.fail(key, "<absent>", yaw ? "the start {x, y, yaw} [m, m, rad]" : "the goal {x, y} [m]");
  ConfigReader reader = parent.child(key);
  for (const char* coordinate : { "x", "y" })
    if (!reader.has(coordinate))
      reader.fail(coordinate, "<absent>", "a coordinate [m]");
  const PlanePoint p{ reader.getDouble("x", 0.0, -kMaxCoordinate, kMaxCoordinate),
                      reader.getDouble("y", 0.0, -kMaxCoordinate, kMaxCoordinate) };
  if (yaw)
    *yaw = reader.getDouble("yaw", 0.0, -2.0 * M_PI, 2.0 * M_PI);
  reader.finish();
  return p;
}

FixedMap mapFromYaml(ConfigReader reader)
{
  FixedMap map;
  const PlanePoint head = pointFromYaml(reader, "start", &map.start.yaw);
  map.start.x = head.x;
  map.start.y = head.y;
  map.goal = pointFromYaml(reader, "goal", nullptr);
  for (ConfigReader& entry : reader.childList("obstacles"))
  {
    Obstacle o;
    readFields(entry, obstacleFields(), o);
    entry.finish();
    validateObstacle(o, entry.context());
    // Arena-free checks here; the body (its length) and the arena in checkLayout.
    if (footprintDistance(o, 0.0, head) <= 0.0)
      fail(entry.context(), "x", doubleToYamlText(o.x), "an obstacle that leaves the start " +
                                                            pointText(head.x, head.y) + " free");
    if (footprintDistance(o, 0.0, map.goal) <= 0.0)
      fail(entry.context(), "x", doubleToYamlText(o.x), "an obstacle that leaves the goal " +
                                                            pointText(map.goal.x, map.goal.y) + " free");
    map.obstacles.push_back(o);
  }
  reader.finish();
  return map;
}

const char* const kMixtureForms =
    "a list of random layout names of this file, or a mapping of names to {random: {...}}";

ObstacleLayout layoutFromYaml(ConfigReader entry, const std::string& name);

/// A mixture's entry: the names it lists (members resolved by ObstacleLayoutLibrary::fromYaml) or the random
/// layouts it holds (the record's form).
LayoutMixture mixtureFromYaml(ConfigReader& entry)
{
  LayoutMixture mixture;
  const ConfigReader::ValueKind kind = entry.kind("mixture");
  if (kind == ConfigReader::ValueKind::list)
    mixture.names = entry.getStringList("mixture", {});
  else if (kind == ConfigReader::ValueKind::mapping)
  {
    ConfigReader held = entry.child("mixture");
    for (const std::string& name : held.keys())
    {
      const ObstacleLayout member = layoutFromYaml(held.child(name), name);
      if (!member.random())
        fail(entry.context(), "mixture", name, "members that are random layouts ({random: {...}})");
      mixture.names.push_back(name);
      mixture.members.push_back(*member.random());
    }
  }
  else
    entry.fail("mixture", kind == ConfigReader::ValueKind::scalar ? entry.getString("mixture", "") : "<null>",
               kMixtureForms);
  if (mixture.names.empty())
    entry.fail("mixture", "[]", std::string(kMixtureForms) + " (at least one)");
  for (std::size_t i = 0; i < mixture.names.size(); ++i)
    if (std::find(mixture.names.begin(), mixture.names.begin() + i, mixture.names[i]) != mixture.names.begin() + i)
      entry.fail("mixture", mixture.names[i], "each member once");
  return mixture;
}

ObstacleLayout layoutFromYaml(ConfigReader entry, const std::string& name)
{
  ObstacleLayout layout;
  layout.name = name;
  layout.context = entry.context();
  const bool is_random = entry.has("random"), is_map = entry.has("map"), is_mixture = entry.has("mixture");
  ConfigReader random = entry.child("random");
  ConfigReader map = entry.child("map");
  std::optional<LayoutMixture> mixture;
  if (is_mixture)
    mixture = mixtureFromYaml(entry);
  entry.finish();
  const int kinds = int(is_random) + int(is_map) + int(is_mixture);
  if (kinds != 1)
    throw ConfigError(entry.context() + ": " +
                      (kinds == 0 ? "neither 'random', 'map' nor 'mixture'"
                                  : "more than one of 'random', 'map' and 'mixture'") +
                      ": expected exactly one of {random: {...}}, {map: {...}} or {mixture: [...]}");
  if (mixture)
    layout.spec = *mixture;
  else if (is_random)
    layout.spec = randomFromYaml(random);
  else
    layout.spec = mapFromYaml(map);
  return layout;
}

/// The members of the mixtures that list names: the random layouts of `layouts` so named (a map or a mixture
/// is refused).
void resolveMixtures(std::map<std::string, ObstacleLayout>& layouts, const std::vector<std::string>& order,
                     const std::string& source)
{
  for (auto& named : layouts)
  {
    ObstacleLayout& layout = named.second;
    LayoutMixture* mixture = std::get_if<LayoutMixture>(&layout.spec);
    if (!mixture || !mixture->members.empty())
      continue;
    for (const std::string& member : mixture->names)
    {
      const auto it = layouts.find(member);
      if (it == layouts.end())
        throw unknownNameError(layout.context + ": mixture", "obstacle layout", member, order);
      if (!it->second.random())
        fail(layout.context, "mixture", member,
             "the name of a random layout of " + source + " (a map has its own start and goal; a mixture's "
             "members are not mixtures)");
      mixture->members.push_back(*it->second.random());
    }
  }
}

// ---- checks ----------------------------------------------------------------------------------------------

void checkRandom(const RandomLayout& r, const std::string& context, const ArenaBox& arena)
{
  const double smaller_half = std::min(arena.half_x, arena.half_y);
  if (r.clearance >= 2.0 * std::hypot(arena.half_x, arena.half_y))
    fail(context, "clearance", doubleToYamlText(r.clearance),
         "less than the arena's diagonal " + doubleToYamlText(2.0 * std::hypot(arena.half_x, arena.half_y)) +
             " [m] (no point of the arena is that far from the goal)");
  // The largest obstacle of each shape, with the longest path, must fit into the arena however it is turned.
  double largest = 0.0;
  const double longest = r.boxLengthRange().max;
  for (const ObstacleShape shape : r.shapes)
  {
    const bool box = shape == ObstacleShape::BOX;
    const double bounding = box ? 0.5 * std::hypot(longest, r.box_side.max) : r.cylinder_radius.max;
    if (bounding > smaller_half)
      fail(context, box ? (r.box_length ? "box_length" : "box_side") : "cylinder_radius",
           doubleToYamlText(box ? longest : r.cylinder_radius.max),
           "an obstacle that fits into the arena's half side " + doubleToYamlText(smaller_half) + " [m]");
    largest = std::max(largest, bounding);
  }
  if (r.moving == 0)
    return;
  for (const ObstacleMotion motion : r.motions)
  {
    const double reach = (motion == ObstacleMotion::SEGMENT ? 0.5 : 1.0) * r.path_length.max + largest;
    if (reach > smaller_half)
      fail(context, "path_length", doubleToYamlText(r.path_length.max),
           std::string("a ") + obstacleMotionName(motion) + " path that fits with its obstacle into the arena's " +
               "half side " + doubleToYamlText(smaller_half) + " [m]");
  }
}

void checkMap(const FixedMap& map, const std::string& context, const ArenaBox& arena, double body_length,
              const ReachabilityGrid& grid)
{
  const PlanePoint head{ map.start.x, map.start.y }, tail = startTail(map.start, body_length);
  const auto inside = [&arena](const PlanePoint& p) {
    return std::fabs(p.x) <= arena.half_x && std::fabs(p.y) <= arena.half_y;
  };
  const std::string start_text = "{x: " + doubleToYamlText(map.start.x) + ", y: " + doubleToYamlText(map.start.y) +
                                 ", yaw: " + doubleToYamlText(map.start.yaw) + "}";
  if (!inside(head) || !inside(tail))
    fail(context, "start", start_text,
         "a start whose body (" + doubleToYamlText(body_length) + " m behind the head) lies inside the arena");
  if (!inside(map.goal))
    fail(context, "goal", pointText(map.goal.x, map.goal.y), "a goal inside the arena");
  for (std::size_t i = 0; i < map.obstacles.size(); ++i)
  {
    const std::string entry = context + ": obstacles[" + std::to_string(i) + "]";
    Obstacle at_start = map.obstacles[i];  // where it is at time 0: (x, y) whatever its motion
    at_start.motion = ObstacleMotion::STATIC;
    if (!insideArena(map.obstacles[i], arena))
      fail(entry, "x", doubleToYamlText(map.obstacles[i].x), "an obstacle inside the arena over its whole path");
    if (pathClearance(at_start, head, tail) <= 0.0)
      fail(context, "start", start_text, "a start body clear of obstacles[" + std::to_string(i) + "]");
  }
  if (!goalReachable(map.obstacles, arena, map.start, map.goal, grid.goal_radius, grid.inflate, grid.cell))
    fail(context, "obstacles", "<a list of " + std::to_string(map.obstacles.size()) + ">",
         "a path from the start to within " + doubleToYamlText(grid.goal_radius) +
             " m of the goal for the snake (obstacles grown by " + doubleToYamlText(grid.inflate) + " m)");
}
}  // namespace

void RandomLayout::validate() const
{
  if (moving > count)
    throw ConfigError("key 'moving': value '" + std::to_string(moving) + "' is invalid: expected at most count (" +
                      std::to_string(count) + ")");
  if (on_line > count - moving)
    throw ConfigError("key 'on_line': value '" + std::to_string(on_line) +
                      "' is invalid: expected at most the static obstacles, count - moving (" +
                      std::to_string(count - moving) + ")");
  if (shapes.empty())
    throw ConfigError("key 'shapes': value '[]' is invalid: expected a list of names out of " +
                      describeChoices(kShapeNames));
  if (moving > 0 && motions.empty())
    throw ConfigError("key 'motions': value '[]' is invalid: expected a list of names out of " +
                      describeChoices(kMovingMotionNames) + " when obstacles move");
}

ObstacleLayoutLibrary ObstacleLayoutLibrary::fromYaml(const YAML::Node& root, const std::string& source)
{
  ObstacleLayoutLibrary library;
  library.source_ = source;
  ConfigReader top(root, source);
  ConfigReader layouts = top.child("layouts");
  for (const std::string& name : layouts.keys())
  {
    if (name.empty())
      throw ConfigError(source + ": layouts: a layout with an empty name");
    library.layouts_[name] = layoutFromYaml(layouts.child(name), name);
    library.order_.push_back(name);
  }
  top.finish();
  resolveMixtures(library.layouts_, library.order_, source);
  if (library.order_.empty())
    throw ConfigError(source + ": key 'layouts': no layout defined: expected a mapping of layout names to "
                               "{random: {...}} or {map: {...}}");
  return library;
}

ObstacleLayoutLibrary ObstacleLayoutLibrary::load(const std::string& path)
{
  return fromYaml(loadYamlFile(path), path);
}

const ObstacleLayout& ObstacleLayoutLibrary::get(const std::string& name) const
{
  const auto it = layouts_.find(name);
  if (it != layouts_.end())
    return it->second;
  throw unknownNameError(source_, "obstacle layout", name, order_);
}

std::vector<std::string> ObstacleLayoutLibrary::names() const
{
  return order_;
}

std::vector<Obstacle> arenaWalls(const ArenaBox& arena, double thickness, double height)
{
  std::vector<Obstacle> walls;
  for (const int side : { -1, 1 })
  {
    Obstacle across;  // at x = +-(half_x + thickness / 2), over the whole width and the corners
    across.x = side * (arena.half_x + thickness / 2);
    across.length = thickness;
    across.width = 2 * (arena.half_y + thickness);
    across.height = height;
    Obstacle along = across;  // at y = +-(half_y + thickness / 2), between the two others
    along.x = 0.0;
    along.y = side * (arena.half_y + thickness / 2);
    along.length = 2 * arena.half_x;
    along.width = thickness;
    walls.push_back(across);
    walls.push_back(along);
  }
  return walls;
}

YAML::Node obstacleToYaml(const Obstacle& obstacle)
{
  return fieldsToYaml(obstacleFields(), obstacle);
}

void checkLayout(const ObstacleLayout& layout, const ArenaBox& arena, double body_length,
                 const ReachabilityGrid& grid)
{
  if (const RandomLayout* random = layout.random())
    checkRandom(*random, layout.context + ": random", arena);
  else if (const LayoutMixture* mixture = layout.mixture())
    for (std::size_t i = 0; i < mixture->names.size(); ++i)
      checkRandom(mixture->members[i], layout.context + ": mixture: " + mixture->names[i], arena);
  else
    checkMap(*layout.map(), layout.context + ": map", arena, body_length, grid);
}

std::size_t layoutMemberIndex(std::uint64_t episode_seed, std::size_t members)
{
  std::mt19937_64 rng(streamSeed(episode_seed, kLayoutMemberStream));
  return uniformIndex(rng, members);
}

std::uint64_t layoutAttemptSeed(std::uint64_t episode_seed, int attempt)
{
  return streamSeed(streamSeed(episode_seed, kLayoutStream), static_cast<std::uint64_t>(attempt));
}

std::optional<std::vector<Obstacle>> drawRandomObstacles(const RandomLayout& random, const ArenaBox& arena,
                                                         const StartPose& start, const PlanePoint& goal,
                                                         double body_length, std::uint64_t attempt_seed)
{
  std::mt19937_64 rng(attempt_seed);
  const PlanePoint head{ start.x, start.y }, tail = startTail(start, body_length);
  // The line from the head to the goal and its unit normal, for the on-line obstacles.
  const double dx = goal.x - head.x, dy = goal.y - head.y, length = std::hypot(dx, dy);
  const double nx = length > 0.0 ? -dy / length : 0.0, ny = length > 0.0 ? dx / length : 0.0;
  std::vector<Obstacle> obstacles;
  for (int i = 0; i < random.count; ++i)
  {
    Obstacle o;
    o.shape = random.shapes[uniformIndex(rng, random.shapes.size())];
    if (o.shape == ObstacleShape::BOX)
    {
      o.length = uniformReal(rng, random.boxLengthRange().min, random.boxLengthRange().max);
      o.width = uniformReal(rng, random.box_side.min, random.box_side.max);
      o.yaw = uniformReal(rng, -M_PI, M_PI);
    }
    else
      o.radius = uniformReal(rng, random.cylinder_radius.min, random.cylinder_radius.max);
    o.height = random.height;
    double path = 0.0;
    if (i >= random.count - random.moving)
    {
      o.motion = random.motions[uniformIndex(rng, random.motions.size())];
      o.speed = uniformReal(rng, random.speed.min, random.speed.max);
      path = uniformReal(rng, random.path_length.min, random.path_length.max);
    }
    const double bounding = obstacleBoundingRadius(o);
    bool placed = false;
    for (int attempt = 0; attempt < kMaxPlacementTries && !placed; ++attempt)
    {
      if (i < random.on_line && attempt < kMaxPlacementTries / 2)
      {
        // A point of the line from the head to the goal, moved up to line_offset along its normal. A line with
        // no room for it (short, or over the start body) leaves the second half of the tries to anywhere.
        const double along = uniformReal(rng, 0.0, 1.0);
        const double across = uniformReal(rng, -random.line_offset, random.line_offset);
        o.x = head.x + along * dx + across * nx;
        o.y = head.y + along * dy + across * ny;
      }
      else
      {
        o.x = uniformReal(rng, -arena.half_x + bounding, arena.half_x - bounding);
        o.y = uniformReal(rng, -arena.half_y + bounding, arena.half_y - bounding);
      }
      if (o.motion != ObstacleMotion::STATIC)
      {
        // SEGMENT: from (x, y) `path` along the heading; CIRCLE: (x, y) on a circle of radius `path` whose
        // centre lies against the heading.
        const double heading = uniformReal(rng, -M_PI, M_PI);
        const double ux = std::cos(heading), uy = std::sin(heading);
        if (o.motion == ObstacleMotion::SEGMENT)
        {
          o.to_x = o.x + path * ux;
          o.to_y = o.y + path * uy;
        }
        else
        {
          o.centre_x = o.x - path * ux;
          o.centre_y = o.y - path * uy;
        }
      }
      placed = insideArena(o, arena) && pathClearance(o, goal, goal) >= random.clearance &&
               pathClearance(o, head, tail) >= random.clearance;
    }
    if (!placed)
      return std::nullopt;
    obstacles.push_back(o);
  }
  return obstacles;
}

std::vector<Obstacle> drawLayout(const ObstacleLayout& layout, const ArenaBox& arena, const StartPose& start,
                                 const PlanePoint& goal, double body_length, std::uint64_t episode_seed,
                                 const ReachabilityGrid& grid)
{
  if (const FixedMap* map = layout.map())
    return map->obstacles;
  const LayoutMixture* mixture = layout.mixture();
  const std::size_t member = mixture ? layoutMemberIndex(episode_seed, mixture->members.size()) : 0;
  const RandomLayout& random = mixture ? mixture->members[member] : *layout.random();
  int placed = 0, unplaced = 0, attempt = 0;
  for (; attempt < kMaxLayoutAttempts && unplaced < kMaxUnplacedDraws; ++attempt)
  {
    const std::optional<std::vector<Obstacle>> drawn =
        drawRandomObstacles(random, arena, start, goal, body_length, layoutAttemptSeed(episode_seed, attempt));
    if (!drawn)
    {
      ++unplaced;
      continue;
    }
    ++placed;
    if (goalReachable(*drawn, arena, start, goal, grid.goal_radius, grid.inflate, grid.cell))
      return *drawn;
  }
  const std::string context = layout.context + (mixture ? ": mixture: " + mixture->names[member] : ": random");
  const std::string episode = " (" + std::to_string(attempt) + " draws for the episode of seed " +
                              std::to_string(episode_seed) + ", start " + pointText(start.x, start.y) + ", goal " +
                              pointText(goal.x, goal.y) + ")";
  if (unplaced == kMaxUnplacedDraws)
    fail(context, "clearance", doubleToYamlText(random.clearance),
         "a clearance [m] that leaves room for " + std::to_string(random.count) + " obstacles inside the arena: " +
             std::to_string(unplaced) + " draws did not place them all" + episode);
  fail(context, "count", std::to_string(random.count),
       "fewer or smaller obstacles: each of " + std::to_string(placed) +
           " complete draws blocked every path to the goal" + episode);
}

}  // namespace snake_ddqn
