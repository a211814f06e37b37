// The accuracy of any GoalDetector on a labelled data set (detector_dataset.h): detection rate by distance,
// bearing and range errors, false detections on frames without the goal, and the same per condition
// (occlusion, the goal at the image's edge, pixel noise, green distractors).
#ifndef SNAKE_DDQN_RL_PERCEPTION_DETECTOR_ACCURACY_H
#define SNAKE_DDQN_RL_PERCEPTION_DETECTOR_ACCURACY_H

#include <cstddef>
#include <string>
#include <vector>

#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/rl/perception/goal_detector.h"

namespace snake_ddqn
{
/// A frame shows the goal when at least this many of its pixels are the goal's [px] (fewer: neither a goal frame
/// nor a frame without it; the plant at 4 m covers about 10).
constexpr int kGoalInViewPixels = 4;
/// A frame is clear when less than this fraction of the goal is hidden and its box touches neither side.
constexpr double kClearOcclusion = 0.05;
/// A detection is on the goal when its box's centre column lies within this margin of the goal's true box [px].
constexpr int kOnGoalMarginPixels = 2;

/// One row of the report: frames with the goal in view that share a condition.
struct DetectionRow
{
  std::string name;
  int frames = 0;
  int on_goal = 0;      ///< detected, on the goal
  int elsewhere = 0;    ///< detected, but not on the goal (a distractor, an obstacle)
  double bearing_sq_sum = 0.0, bearing_max = 0.0;  ///< over on-goal detections [rad^2], [rad]
  double range_abs_sum = 0.0;                      ///< over on-goal detections with a finite range [m]
  int range_count = 0;
  double detectionRate() const { return frames > 0 ? static_cast<double>(on_goal) / frames : 0.0; }
  double bearingRms() const;  ///< [rad]; NaN when nothing was detected on the goal
};

/// Frames without the goal that share a condition, and how many the detector saw a goal in.
struct FalsePositiveRow
{
  std::string name;
  int frames = 0;
  int detections = 0;
};

/// What the detector made of one frame the report counted (a frame with the goal in view or without it).
struct FrameOutcome
{
  std::size_t label = 0;  ///< its index in the data set's labels
  GoalDetection detection;
  /// on_goal, elsewhere (detected, not on the goal), missed (the goal in view, nothing detected), false (no goal
  /// pixel, detected) or none (no goal pixel, nothing detected)
  std::string outcome;
};

struct DetectorAccuracy
{
  std::vector<DetectionRow> by_distance;   ///< clear frames, by the goal's range from the camera
  /// Clear, occluded, at the edge, noisy, beside a green distractor, beside a plant-sized one in view, the head
  /// rolled or pitched by 10 deg or more (frames taken in the gait).
  std::vector<DetectionRow> by_condition;
  /// All frames without the goal; those with green distractors; those with a plant-sized green distractor in view
  /// (at least kGoalInViewPixels of it); those with none in view (of the frames whose label says).
  std::vector<FalsePositiveRow> false_positives;
  double seconds_per_frame = 0.0;  ///< the detector's mean time [s]
  std::vector<FrameOutcome> frames;  ///< every counted frame, in the data set's order
};

/// Runs `detector` on every frame of `dataset` (frames read from disk one at a time). Needs the labels'
/// bearing_deg, range_m, occlusion and at_edge (std::runtime_error naming the line otherwise).
DetectorAccuracy measureDetector(const GoalDetector& detector, const DetectorDataset& dataset);

/// The tables as GitHub markdown, headed by `title`.
std::string accuracyMarkdown(const std::string& title, const DetectorAccuracy& accuracy);

/// The frames' outcomes as CSV with a header: the frame's image, the label's visible, goal_pixels, range_m,
/// green_distractors, plant_sized_green_pixels, then the outcome, the detection's confidence, box (inclusive pixels), bearing_deg and range_m
/// (empty when nothing was detected), for looking at what a detector gets wrong.
std::string frameOutcomesCsv(const DetectorAccuracy& accuracy, const DetectorDataset& dataset);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_PERCEPTION_DETECTOR_ACCURACY_H
