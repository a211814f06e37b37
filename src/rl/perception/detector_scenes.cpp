#include "snake_ddqn/rl/perception/detector_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPlantProbability = 0.7;
constexpr double kGreenDistractorProbability = 0.5;
constexpr double kOccluderProbability = 0.3;
constexpr double kNearest = 0.25;   // the plant's and distractors' nearest range [m]
constexpr double kFarthest = 4.2;   // a little beyond the default far (4 m): some frames show nothing [m]
constexpr double kBeyondView = 5.0 * kRadiansPerDegree;  // the plant's bearing reaches this far past the view's sides [rad]
constexpr double kMaxNoiseSigma = 10.0;     // [0, 255 units]

/// HSV (hue [deg], saturation, value in [0, 1]) to linear RGB.
Colour hsv(double hue, double saturation, double value)
{
  const double h = std::fmod(std::fmod(hue, 360.0) + 360.0, 360.0) / 60.0;
  const double c = value * saturation;
  const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  const double m = value - c;
  double r = 0, g = 0, b = 0;
  if (h < 1)
    r = c, g = x;
  else if (h < 2)
    r = x, g = c;
  else if (h < 3)
    g = c, b = x;
  else if (h < 4)
    g = x, b = c;
  else if (h < 5)
    r = x, b = c;
  else
    r = c, b = x;
  return Colour{ r + m, g + m, b + m };
}

/// Uniform over the union [a0, a1) u [b0, b1).
double eitherRange(std::mt19937_64& rng, double a0, double a1, double b0, double b1)
{
  const double u = uniformReal(rng, 0.0, (a1 - a0) + (b1 - b0));
  return u < a1 - a0 ? a0 + u : b0 + (u - (a1 - a0));
}

/// A non-green surface colour of the split's palette (grounds, obstacles).
Colour surfaceColour(DetectorSplit split, std::mt19937_64& rng, double value_lo, double value_hi)
{
  const double value = uniformReal(rng, value_lo, value_hi);
  if (split == DetectorSplit::TRAIN)
    return hsv(eitherRange(rng, 0.0, 60.0, 180.0, 260.0), uniformReal(rng, 0.15, 0.6), value);
  if (uniform01(rng) < 0.3)
    return hsv(uniformReal(rng, 0.0, 360.0), uniformReal(rng, 0.0, 0.1), value);  // greys
  return hsv(uniformReal(rng, 260.0, 360.0), uniformReal(rng, 0.1, 0.6), value);
}

Colour greenColour(std::mt19937_64& rng)
{
  return hsv(uniformReal(rng, 95.0, 145.0), uniformReal(rng, 0.6, 0.9), uniformReal(rng, 0.55, 0.9));
}

/// A point at `range` [m] and `bearing` [rad] from the camera at (camera_x, 0) looking along +x.
void placeAt(double camera_x, double range, double bearing, double& x, double& y)
{
  x = camera_x + range * std::cos(bearing);
  y = range * std::sin(bearing);
}

Distractor randomDistractor(DetectorSplit split, std::mt19937_64& rng)
{
  Distractor d;
  const double kind = uniform01(rng);
  const bool second_kind = kind < 0.5;
  if (split == DetectorSplit::TRAIN)
  {
    if (kind < 1.0 / 3.0)
    {
      d.shape = DistractorShape::SPHERE;
      d.radius = uniformReal(rng, 0.04, 0.2);
    }
    else if (kind < 2.0 / 3.0)
    {
      d.shape = DistractorShape::CYLINDER;  // a post: as thin as the plant's stem or thinner, flat on top
      d.radius = uniformReal(rng, 0.02, 0.08);
      d.height = uniformReal(rng, 0.1, 0.5);
    }
    else
    {
      d.shape = DistractorShape::BOX;  // a cube, roughly
      const double side = uniformReal(rng, 0.08, 0.3);
      d.length = side * uniformReal(rng, 0.8, 1.25);
      d.width = side * uniformReal(rng, 0.8, 1.25);
      d.height = side * uniformReal(rng, 0.8, 1.25);
      d.yaw = uniformReal(rng, -M_PI, M_PI);
    }
  }
  else if (second_kind)
  {
    d.shape = DistractorShape::CYLINDER;  // a barrel: wider than the plant, flat on top
    d.radius = uniformReal(rng, 0.1, 0.25);
    d.height = uniformReal(rng, 0.1, 0.4);
  }
  else
  {
    d.shape = DistractorShape::BOX;  // a thin slab on its edge
    d.length = uniformReal(rng, 0.3, 0.6);
    d.width = uniformReal(rng, 0.02, 0.06);
    d.height = uniformReal(rng, 0.15, 0.5);
    d.yaw = uniformReal(rng, -M_PI, M_PI);
  }
  return d;
}

/// Its footprint's radius [m].
double footprint(const Distractor& d)
{
  if (d.shape == DistractorShape::BOX)
    return 0.5 * std::hypot(d.length, d.width);
  return d.radius;
}

int countLabel(const CameraFrame& frame, std::uint16_t label)
{
  return static_cast<int>(std::count(frame.labels.begin(), frame.labels.end(), label));
}
}  // namespace

bool isPlantSized(const Distractor& d, const PlantConfig& plant, double camera_x)
{
  double width = 0.0;
  if (d.shape == DistractorShape::SPHERE)
    return false;
  if (d.shape == DistractorShape::CYLINDER)
    width = 2.0 * d.radius;
  else
  {
    // A box's extent across the line of sight: its two sides' projections.
    const double across = d.yaw - std::atan2(d.y, d.x - camera_x);
    width = d.length * std::abs(std::sin(across)) + d.width * std::abs(std::cos(across));
  }
  const double diameter = 2.0 * plant.radius;
  return d.height >= plant.height * 2.0 / 3.0 && d.height <= plant.height * 4.0 / 3.0 && width >= 0.5 * diameter &&
         width <= 1.5 * diameter;
}

DetectorSplit detectorSplitFromName(const std::string& name)
{
  if (name == "train")
    return DetectorSplit::TRAIN;
  if (name == "held_out")
    return DetectorSplit::HELD_OUT;
  throw std::invalid_argument("split: value '" + name + "' is invalid: expected train or held_out");
}

DetectorScene randomDetectorScene(DetectorSplit split, const CameraConfig& camera, std::mt19937_64& rng)
{
  const bool train = split == DetectorSplit::TRAIN;
  DetectorScene scene;
  CameraAppearance& a = scene.appearance;

  // Ground and sky.
  a.ground_pattern = train ? (uniform01(rng) < 0.5 ? GroundPattern::PLAIN : GroundPattern::CHECKER)
                           : (uniform01(rng) < 0.5 ? GroundPattern::STRIPES : GroundPattern::MOTTLED);
  a.ground = surfaceColour(split, rng, 0.3, 0.8);
  a.ground_alternate = surfaceColour(split, rng, 0.3, 0.8);
  a.ground_tile = uniformReal(rng, 0.1, 0.6);
  a.sky = hsv(uniformReal(rng, 180.0, 240.0), uniformReal(rng, 0.0, 0.35), uniformReal(rng, 0.7, 1.0));
  // Light.
  const double elevation = (train ? uniformReal(rng, 50.0, 80.0) : uniformReal(rng, 25.0, 50.0)) * kRadiansPerDegree;
  const double azimuth = uniformReal(rng, -M_PI, M_PI);
  a.light_direction = { std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                        std::sin(elevation) };
  a.ambient = train ? uniformReal(rng, 0.35, 0.55) : eitherRange(rng, 0.25, 0.35, 0.55, 0.65);
  a.diffuse = train ? uniformReal(rng, 0.45, 0.65) : eitherRange(rng, 0.35, 0.45, 0.65, 0.75);
  // Materials.
  a.static_obstacle = surfaceColour(split, rng, 0.35, 0.9);
  a.goal = greenColour(rng);

  const double camera_x = camera.mount.x;
  const double half_view = 0.5 * camera.horizontal_fov * kRadiansPerDegree;
  double plant_range = 0.0, plant_bearing = 0.0;
  scene.has_plant = uniform01(rng) < kPlantProbability;
  if (scene.has_plant)
  {
    plant_range = uniformReal(rng, kNearest, kFarthest);
    plant_bearing = uniformReal(rng, -half_view - kBeyondView, half_view + kBeyondView);
    placeAt(camera_x, plant_range, plant_bearing, scene.plant_x, scene.plant_y);
  }
  auto clearOfPlant = [&](double x, double y, double radius) {
    return !scene.has_plant || std::hypot(x - scene.plant_x, y - scene.plant_y) > radius + camera.plant.radius + 0.05;
  };

  const int distractors = static_cast<int>(uniformIndex(rng, 4));
  for (int k = 0; k < distractors; ++k)
  {
    Distractor d = randomDistractor(split, rng);
    const bool green = uniform01(rng) < kGreenDistractorProbability;
    d.colour = green ? greenColour(rng) : surfaceColour(split, rng, 0.35, 0.9);
    placeAt(camera_x, uniformReal(rng, kNearest + 0.15, kFarthest), uniformReal(rng, -half_view, half_view), d.x, d.y);
    if (!clearOfPlant(d.x, d.y, footprint(d)))
      continue;
    scene.green_distractors += green ? 1 : 0;
    if (green && isPlantSized(d, camera.plant, camera_x))
      scene.plant_sized_green.push_back(a.distractors.size());
    a.distractors.push_back(d);
  }

  const int obstacles = static_cast<int>(uniformIndex(rng, 3));
  for (int k = 0; k < obstacles; ++k)
  {
    Obstacle o;
    o.shape = uniform01(rng) < 0.5 ? ObstacleShape::BOX : ObstacleShape::CYLINDER;
    o.length = uniformReal(rng, 0.1, 0.4);
    o.width = uniformReal(rng, 0.1, 0.4);
    o.radius = uniformReal(rng, 0.05, 0.15);
    o.height = uniformReal(rng, 0.1, 0.5);
    o.yaw = uniformReal(rng, -M_PI, M_PI);
    double range = uniformReal(rng, 0.5, kFarthest), bearing = uniformReal(rng, -half_view, half_view);
    if (k == 0 && scene.has_plant && plant_range > 0.9 && uniform01(rng) < kOccluderProbability)
    {
      // Between the camera and the plant, a little to one side: hides part of it.
      range = uniformReal(rng, 0.35, 0.8) * plant_range;
      bearing = plant_bearing + uniformReal(rng, -1.0, 1.0) * (camera.plant.radius + 0.1) / range;
    }
    placeAt(camera_x, range, bearing, o.x, o.y);
    const double size = o.shape == ObstacleShape::BOX ? 0.5 * std::hypot(o.length, o.width) : o.radius;
    if (std::hypot(o.x, o.y) < 0.3 + size || !clearOfPlant(o.x, o.y, size))
      continue;  // clear of the head and of the plant
    scene.obstacles.push_back(o);
  }
  scene.noise_sigma = uniformReal(rng, 0.0, kMaxNoiseSigma);
  return scene;
}

DetectorScene sceneAtHeadPose(const DetectorScene& rest, double head_x, double head_y, double head_yaw)
{
  const double c = std::cos(head_yaw), s = std::sin(head_yaw);
  auto move = [&](double& x, double& y) {
    const double rx = x, ry = y;
    x = head_x + c * rx - s * ry;
    y = head_y + s * rx + c * ry;
  };
  DetectorScene scene = rest;
  move(scene.plant_x, scene.plant_y);
  for (Obstacle& o : scene.obstacles)
  {
    move(o.x, o.y);
    o.yaw = wrapRadians(o.yaw + head_yaw);
  }
  for (Distractor& d : scene.appearance.distractors)
  {
    move(d.x, d.y);
    d.yaw = wrapRadians(d.yaw + head_yaw);
  }
  return scene;
}

DetectorLabel renderDetectorScene(SnakeWorld& world, const CameraConfig& camera, const DetectorScene& scene,
                                  std::mt19937_64& rng, CameraFrame& frame)
{
  world.reset(0.0, 0.0, 0.0);
  return renderDetectorSceneAsPosed(world, camera, scene, rng, frame);
}

DetectorLabel renderDetectorSceneAsPosed(SnakeWorld& world, const CameraConfig& camera, const DetectorScene& scene,
                                         std::mt19937_64& rng, CameraFrame& frame)
{
  if (scene.has_plant)
    world.setPlant(camera.plant, scene.plant_x, scene.plant_y);
  else
    world.clearPlant();
  world.setObstacles(scene.obstacles);
  world.renderCamera(camera, scene.appearance, frame);

  DetectorLabel label;
  label.goal_pixels = countLabel(frame, kLabelGoal);
  label.visible = label.goal_pixels > 0;
  label.green_distractors = scene.green_distractors;
  label.obstacles = static_cast<int>(scene.obstacles.size());
  label.noise_sigma = scene.noise_sigma;
  label.bearing = label.range = label.occlusion = std::numeric_limits<double>::quiet_NaN();
  label.at_edge = 0;
  const LinkPose head = world.linkPoses().front();
  const EulerZyx head_angles = eulerZyx(head.qx, head.qy, head.qz, head.qw);
  label.head_roll = head_angles.roll;
  label.head_pitch = -head_angles.pitch;  // nose up positive: the head's x axis rising out of the horizontal
  if (scene.has_plant)
  {
    // The camera's optical centre in the world: the head's pose and the mount.
    const double yaw = world.headYaw();
    const double cx = world.headX() + std::cos(yaw) * camera.mount.x - std::sin(yaw) * camera.mount.y;
    const double cy = world.headY() + std::sin(yaw) * camera.mount.x + std::cos(yaw) * camera.mount.y;
    label.range = std::hypot(scene.plant_x - cx, scene.plant_y - cy);
    label.bearing = wrapRadians(std::atan2(scene.plant_y - cy, scene.plant_x - cx) - yaw);
  }
  if (label.visible)
  {
    PixelBox& box = label.box;
    box = PixelBox{ frame.width, -1, frame.height, -1 };
    for (int v = 0; v < frame.height; ++v)
      for (int u = 0; u < frame.width; ++u)
        if (frame.labels[frame.index(u, v)] == kLabelGoal)
        {
          box.column_min = std::min(box.column_min, u);
          box.column_max = std::max(box.column_max, u);
          box.row_min = std::min(box.row_min, v);
          box.row_max = std::max(box.row_max, v);
        }
    label.at_edge = box.column_min == 0 || box.column_max == frame.width - 1 ? 1 : 0;
  }
  if (scene.has_plant)
  {
    // The plant alone: what obstacles and distractors hide of it (the image's edge is not occlusion).
    CameraAppearance bare = scene.appearance;
    bare.distractors.clear();
    world.setObstacles({});
    CameraFrame alone;
    world.renderCamera(camera, bare, alone);
    const int unoccluded = countLabel(alone, kLabelGoal);
    label.occlusion = unoccluded > 0 ? 1.0 - static_cast<double>(label.goal_pixels) / unoccluded : 0.0;
    world.setObstacles(scene.obstacles);
  }
  label.plant_sized_green_pixels = 0;
  if (!scene.plant_sized_green.empty())
  {
    // The pixels that show a distractor with them and another thing without them.
    CameraAppearance without = scene.appearance;
    without.distractors.clear();
    for (std::size_t k = 0; k < scene.appearance.distractors.size(); ++k)
      if (std::find(scene.plant_sized_green.begin(), scene.plant_sized_green.end(), k) == scene.plant_sized_green.end())
        without.distractors.push_back(scene.appearance.distractors[k]);
    CameraFrame reduced;
    world.renderCamera(camera, without, reduced);
    for (std::size_t i = 0; i < frame.labels.size(); ++i)
      label.plant_sized_green_pixels +=
          frame.labels[i] == kLabelDistractor && reduced.labels[i] != kLabelDistractor ? 1 : 0;
  }
  for (std::uint8_t& channel : frame.rgb)
  {
    const double noisy = channel + scene.noise_sigma * standardNormal(rng);
    channel = static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, std::round(noisy))));
  }
  return label;
}

}  // namespace snake_ddqn
