// A layout as the layouts file writes it, every value in effect: the record of a run's obstacles, which
// ObstacleLayoutLibrary::fromYaml reads back to the same layout.
#include "snake_ddqn/rl/obstacles/obstacle_layouts.h"

#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
YAML::Node obstacleLayoutToYaml(const ObstacleLayout& layout)
{
  YAML::Node entry(YAML::NodeType::Map);
  const auto flow = [](std::vector<std::string> items) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string& item : items)
      list.push_back(item);
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  };
  const auto range = [&flow](const ValueRange& r) {
    return flow({ doubleToYamlText(r.min), doubleToYamlText(r.max) });
  };
  if (const LayoutMixture* mixture = layout.mixture())
  {
    // The members held, so that the record stands alone.
    YAML::Node members(YAML::NodeType::Map);
    for (std::size_t i = 0; i < mixture->names.size(); ++i)
    {
      ObstacleLayout member;
      member.spec = mixture->members[i];
      members[mixture->names[i]] = obstacleLayoutToYaml(member);
    }
    entry["mixture"] = members;
    return entry;
  }
  if (const RandomLayout* r = layout.random())
  {
    std::vector<std::string> shapes, motions;
    for (const ObstacleShape shape : r->shapes)
      shapes.push_back(obstacleShapeName(shape));
    for (const ObstacleMotion motion : r->motions)
      motions.push_back(obstacleMotionName(motion));
    YAML::Node random(YAML::NodeType::Map);
    random["count"] = r->count;
    random["shapes"] = flow(shapes);
    random["box_side"] = range(r->box_side);
    if (r->box_length)
      random["box_length"] = range(*r->box_length);
    random["cylinder_radius"] = range(r->cylinder_radius);
    random["height"] = doubleToYamlText(r->height);
    random["moving"] = r->moving;
    random["motions"] = flow(motions);
    random["speed"] = range(r->speed);
    random["path_length"] = range(r->path_length);
    random["clearance"] = doubleToYamlText(r->clearance);
    random["on_line"] = r->on_line;
    random["line_offset"] = doubleToYamlText(r->line_offset);
    entry["random"] = random;
    return entry;
  }
  const FixedMap& m = *layout.map();
  YAML::Node map(YAML::NodeType::Map);
  map["start"]["x"] = doubleToYamlText(m.start.x);
  map["start"]["y"] = doubleToYamlText(m.start.y);
  map["start"]["yaw"] = doubleToYamlText(m.start.yaw);
  map["goal"]["x"] = doubleToYamlText(m.goal.x);
  map["goal"]["y"] = doubleToYamlText(m.goal.y);
  map["obstacles"] = YAML::Node(YAML::NodeType::Sequence);
  for (const Obstacle& o : m.obstacles)
    map["obstacles"].push_back(obstacleToYaml(o));
  entry["map"] = map;
  return entry;
}

}  // namespace snake_ddqn
