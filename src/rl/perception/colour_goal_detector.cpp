#include "snake_ddqn/rl/perception/colour_goal_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{
const FieldTable<ColourGoalDetectorConfig>& detectorFields()
{
  using C = ColourGoalDetectorConfig;
  static const FieldTable<C> table = {
    field("min_green", &C::min_green, 0, 255, "", "a goal pixel's green at least this"),
    field("green_over_red", &C::green_over_red, 1.0, 255.0, "", "green at least this times red"),
    field("green_over_blue", &C::green_over_blue, 1.0, 255.0, "", "green at least this times blue"),
    field("min_pixels", &C::min_pixels, 1, 1000000, "px", "smaller blobs are no detection"),
    field("full_confidence_pixels", &C::full_confidence_pixels, 1, 1000000, "px", "a blob this large: confidence 1"),
  };
  return table;
}

/// One 8-connected blob of goal-coloured pixels.
struct Blob
{
  std::vector<std::size_t> pixels;  ///< indices into the frame
  PixelBox box;
  double sum_u = 0.0, sum_v = 0.0;  ///< [px]
};
}  // namespace

void ColourGoalDetectorConfig::validate() const
{
  checkFields("colour_goal_detector", detectorFields(), *this);
  if (min_pixels > full_confidence_pixels)
    throw ConfigError("colour_goal_detector: key 'full_confidence_pixels': value '" +
                      std::to_string(full_confidence_pixels) + "' is invalid: expected at least min_pixels (" +
                      std::to_string(min_pixels) + ")");
}

ColourGoalDetector::ColourGoalDetector(const ColourGoalDetectorConfig& config) : config_(config)
{
  config_.validate();
}

GoalDetection ColourGoalDetector::detect(const CameraFrame& frame, const CameraConfig& camera) const
{
  checkFrameMatches(frame, camera);
  const int w = frame.width, h = frame.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<std::uint8_t> mask(n, 0);  // 1: goal-coloured and not yet in a blob
  for (std::size_t i = 0; i < n; ++i)
  {
    const double r = frame.rgb[3 * i], g = frame.rgb[3 * i + 1], b = frame.rgb[3 * i + 2];
    mask[i] = g >= config_.min_green && g >= config_.green_over_red * r && g >= config_.green_over_blue * b;
  }

  Blob best;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < n; ++seed)
  {
    if (!mask[seed])
      continue;
    Blob blob;
    blob.box = PixelBox{ w, -1, h, -1 };
    mask[seed] = 0;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int u = static_cast<int>(i % static_cast<std::size_t>(w));
      const int v = static_cast<int>(i / static_cast<std::size_t>(w));
      blob.pixels.push_back(i);
      blob.sum_u += u;
      blob.sum_v += v;
      blob.box.column_min = std::min(blob.box.column_min, u);
      blob.box.column_max = std::max(blob.box.column_max, u);
      blob.box.row_min = std::min(blob.box.row_min, v);
      blob.box.row_max = std::max(blob.box.row_max, v);
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du)
        {
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nu >= w || nv < 0 || nv >= h)
            continue;
          const std::size_t j = frame.index(nu, nv);
          if (mask[j])
          {
            mask[j] = 0;
            stack.push_back(j);
          }
        }
    }
    if (blob.pixels.size() > best.pixels.size())  // the first of equal blobs (top-left seed) wins
      best = std::move(blob);
  }

  GoalDetection detection;
  const int count = static_cast<int>(best.pixels.size());
  if (count < config_.min_pixels)
    return detection;
  detection.visible = true;
  detection.box = best.box;
  const double u = best.sum_u / count, v = best.sum_v / count;
  detection.bearing = pixelBearing(camera, u, v);
  detection.confidence = std::min(1.0, static_cast<double>(count) / config_.full_confidence_pixels);

  // The depth is to the plant's surface facing the camera, not to its axis: the median horizontal distance plus
  // the radius. The median pixel of a stem seen edge to edge lies r / 2 off its middle, r cos 30 deg behind the
  // nearest point, so the range reads about 0.13 r long (8 mm for the default plant).
  std::vector<double> distances;
  distances.reserve(best.pixels.size());
  for (std::size_t i : best.pixels)
  {
    const double depth = frame.depth[i];
    if (std::isfinite(depth))
      distances.push_back(pixelHorizontalDistance(camera, static_cast<double>(i % static_cast<std::size_t>(w)),
                                                  static_cast<double>(i / static_cast<std::size_t>(w)), depth));
  }
  if (distances.empty())
  {
    detection.range = std::numeric_limits<double>::quiet_NaN();
    return detection;
  }
  const std::size_t mid = distances.size() / 2;
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(mid), distances.end());
  double median = distances[mid];
  if (distances.size() % 2 == 0)
    median = 0.5 * (median + *std::max_element(distances.begin(),
                                               distances.begin() + static_cast<std::ptrdiff_t>(mid)));
  detection.range = median + camera.plant.radius;
  return detection;
}

YAML::Node ColourGoalDetector::describe() const
{
  YAML::Node node;
  node["kind"] = "colour";
  node["min_green"] = config_.min_green;
  node["green_over_red"] = config_.green_over_red;
  node["green_over_blue"] = config_.green_over_blue;
  node["min_pixels"] = config_.min_pixels;
  node["full_confidence_pixels"] = config_.full_confidence_pixels;
  return node;
}

}  // namespace snake_ddqn
