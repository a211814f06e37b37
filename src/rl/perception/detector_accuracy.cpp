#include "snake_ddqn/rl/perception/detector_accuracy.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "snake_ddqn/common/angles.h"

namespace snake_ddqn
{
namespace
{
constexpr double kNoisySigma = 5.0;  // noise sigma from which a frame counts as noisy [0, 255 units]
constexpr double kTiltedHead = 10.0 * kRadiansPerDegree;  // the head's roll or pitch from which a frame counts as tilted

bool onGoal(const DetectorLabel& label, const GoalDetection& d)
{
  const double centre = 0.5 * (d.box.column_min + d.box.column_max);
  return centre >= label.box.column_min - kOnGoalMarginPixels && centre <= label.box.column_max + kOnGoalMarginPixels;
}

void add(DetectionRow& row, const DetectorLabel& label, const GoalDetection& d)
{
  ++row.frames;
  if (!d.visible)
    return;
  if (!onGoal(label, d))
  {
    ++row.elsewhere;
    return;
  }
  ++row.on_goal;
  const double error = std::abs(std::remainder(d.bearing - label.bearing, 2.0 * M_PI));
  row.bearing_sq_sum += error * error;
  row.bearing_max = std::max(row.bearing_max, error);
  if (std::isfinite(d.range))
  {
    row.range_abs_sum += std::abs(d.range - label.range);
    ++row.range_count;
  }
}

std::string percent(int part, int whole)
{
  if (whole == 0)
    return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * part / whole);
  return text;
}

std::string fixed(double value, int digits)
{
  if (!std::isfinite(value))
    return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}
}  // namespace

double DetectionRow::bearingRms() const
{
  return on_goal > 0 ? std::sqrt(bearing_sq_sum / on_goal) : std::numeric_limits<double>::quiet_NaN();
}

DetectorAccuracy measureDetector(const GoalDetector& detector, const DetectorDataset& dataset)
{
  DetectorAccuracy out;
  const double bins[] = { 0.0, 1.0, 2.0, 3.0, 4.0 };
  for (int b = 0; b < 4; ++b)
  {
    DetectionRow row;
    row.name = fixed(bins[b], 0) + "-" + fixed(bins[b + 1], 0) + " m";
    out.by_distance.push_back(row);
  }
  for (const char* name : { "clear", "occluded 5-50%", "occluded 50-100%", "at the image's edge",
                            "noise sigma >= 5", "green distractor in the scene",
                            "plant-sized green distractor in view", "head rolled or pitched 10 deg or more" })
  {
    DetectionRow row;
    row.name = name;
    out.by_condition.push_back(row);
  }
  out.false_positives = { FalsePositiveRow{ "all frames without the goal", 0, 0 },
                          FalsePositiveRow{ "of which with green distractors", 0, 0 },
                          FalsePositiveRow{ "of which a plant-sized green distractor in view", 0, 0 },
                          FalsePositiveRow{ "of which none in view (where known)", 0, 0 } };
  double seconds = 0.0;
  int timed = 0;
  for (std::size_t i = 0; i < dataset.labels.size(); ++i)
  {
    const DetectorLabel& label = dataset.labels[i];
    const bool in_view = label.goal_pixels >= kGoalInViewPixels;
    const bool absent = label.goal_pixels == 0;
    if (!in_view && !absent)
      continue;
    if (in_view && (!std::isfinite(label.bearing) || !std::isfinite(label.range) || !std::isfinite(label.occlusion) ||
                    label.at_edge < 0))
      throw std::runtime_error(dataset.directory + "/labels.csv: line " + std::to_string(i + 2) +
                               ": bearing_deg, range_m, occlusion and at_edge are needed for the accuracy report");
    const CameraFrame frame = readDetectorFrame(dataset, label);
    const auto start = std::chrono::steady_clock::now();
    const GoalDetection d = detector.detect(frame, dataset.camera);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++timed;
    out.frames.push_back(FrameOutcome{ i, d,
                                       absent ? (d.visible ? "false" : "none")
                                              : (!d.visible ? "missed" : onGoal(label, d) ? "on_goal" : "elsewhere") });
    if (absent)
    {
      auto count = [&](FalsePositiveRow& row) {
        ++row.frames;
        row.detections += d.visible ? 1 : 0;
      };
      count(out.false_positives[0]);
      if (label.green_distractors > 0)
        count(out.false_positives[1]);
      if (label.plant_sized_green_pixels >= kGoalInViewPixels)
        count(out.false_positives[2]);
      else if (label.plant_sized_green_pixels >= 0)
        count(out.false_positives[3]);
      continue;
    }
    const bool clear = label.occlusion < kClearOcclusion && label.at_edge == 0;
    if (clear)
    {
      const int bin = std::min(3, std::max(0, static_cast<int>(std::floor(label.range))));
      add(out.by_distance[static_cast<std::size_t>(bin)], label, d);
      add(out.by_condition[0], label, d);
    }
    if (label.occlusion >= kClearOcclusion)
      add(out.by_condition[label.occlusion < 0.5 ? 1 : 2], label, d);
    if (label.at_edge == 1)
      add(out.by_condition[3], label, d);
    if (label.noise_sigma >= kNoisySigma)
      add(out.by_condition[4], label, d);
    if (label.green_distractors > 0)
      add(out.by_condition[5], label, d);
    if (label.plant_sized_green_pixels >= kGoalInViewPixels)
      add(out.by_condition[6], label, d);
    if (std::abs(label.head_roll) >= kTiltedHead || std::abs(label.head_pitch) >= kTiltedHead)
      add(out.by_condition[7], label, d);
  }
  out.seconds_per_frame = timed > 0 ? seconds / timed : 0.0;
  return out;
}

std::string accuracyMarkdown(const std::string& title, const DetectorAccuracy& accuracy)
{
  std::ostringstream out;
  out << "### " << title << "\n\n";
  auto table = [&](const char* first, const std::vector<DetectionRow>& rows) {
    out << "| " << first << " | frames | detected on the goal [%] | detected elsewhere [%] | bearing rms [deg] | "
        << "bearing max [deg] | range mean abs error [m] |\n|---|---|---|---|---|---|---|\n";
    for (const DetectionRow& r : rows)
      out << "| " << r.name << " | " << r.frames << " | " << percent(r.on_goal, r.frames) << " | "
          << percent(r.elsewhere, r.frames) << " | " << fixed(r.bearingRms() / kRadiansPerDegree, 2) << " | "
          << (r.on_goal > 0 ? fixed(r.bearing_max / kRadiansPerDegree, 2) : "-") << " | "
          << (r.range_count > 0 ? fixed(r.range_abs_sum / r.range_count, 3) : "-") << " |\n";
    out << "\n";
  };
  table("goal range (clear frames)", accuracy.by_distance);
  table("condition", accuracy.by_condition);
  out << "| frames without the goal | frames | false detections [%] |\n|---|---|---|\n";
  for (const FalsePositiveRow& r : accuracy.false_positives)
    out << "| " << r.name << " | " << r.frames << " | " << percent(r.detections, r.frames) << " |\n";
  out << "\nMean detection time: " << fixed(accuracy.seconds_per_frame * 1e3, 2) << " ms a frame.\n";
  return out.str();
}

std::string frameOutcomesCsv(const DetectorAccuracy& accuracy, const DetectorDataset& dataset)
{
  std::ostringstream out;
  out << "image,visible,goal_pixels,range_m,green_distractors,plant_sized_green_pixels,outcome,confidence,column_min,column_max,row_min,"
         "row_max,detected_bearing_deg,detected_range_m\n";
  for (const FrameOutcome& f : accuracy.frames)
  {
    const DetectorLabel& label = dataset.labels.at(f.label);
    const GoalDetection& d = f.detection;
    out << label.image << ',' << (label.visible ? 1 : 0) << ',' << label.goal_pixels << ',' << fixed(label.range, 3)
        << ',' << label.green_distractors << ',' << label.plant_sized_green_pixels << ',' << f.outcome << ',';
    if (d.visible)
      out << fixed(d.confidence, 3) << ',' << d.box.column_min << ',' << d.box.column_max << ',' << d.box.row_min
          << ',' << d.box.row_max << ',' << fixed(d.bearing / kRadiansPerDegree, 2) << ',' << fixed(d.range, 3);
    else
      out << ",,,,,,";
    out << "\n";
  }
  return out.str();
}

}  // namespace snake_ddqn
