// Perception below the task: what a detector reports of the goal in one camera frame, and the interface every
// detector (the classical one here, a learned one in agent/) implements. Knows no ROS and no libtorch.
#ifndef SNAKE_DDQN_RL_PERCEPTION_GOAL_DETECTOR_H
#define SNAKE_DDQN_RL_PERCEPTION_GOAL_DETECTOR_H

#include "snake_ddqn/sim/camera.h"

namespace snake_ddqn
{
/// A rectangle of pixels, inclusive: columns [column_min, column_max], rows [row_min, row_max] [px].
struct PixelBox
{
  int column_min = 0;
  int column_max = -1;
  int row_min = 0;
  int row_max = -1;
};

/// The goal as one frame shows it. Bearing and range are from the camera's optical centre, in the head frame's
/// horizontal plane (x forward, y left); with the default mount (0.05 m ahead of the head link's centre, no
/// pitch) the bearing is beta's (Eq. 8) up to that offset.
struct GoalDetection
{
  bool visible = false;   ///< false: no goal found; the other fields are then meaningless
  double bearing = 0.0;   ///< [rad], positive to the left, as beta is
  double range = 0.0;     ///< horizontal distance to the plant's axis [m]; NaN if no pixel had a finite depth
  PixelBox box;           ///< the pixels the detection covers
  double confidence = 0.0;  ///< [0, 1]
};

/// Turns a frame into a detection of the goal. A detector reads rgb and depth only, never the label image (a
/// real camera has none), so the same detector runs on a renderer's frame and on a device's.
class GoalDetector
{
public:
  virtual ~GoalDetector() = default;
  /// `frame` as taken by `camera` (its size must match: else std::invalid_argument).
  virtual GoalDetection detect(const CameraFrame& frame, const CameraConfig& camera) const = 0;
  /// What the detector is, as a mapping whose `kind` names it and whose other keys are what changes its
  /// detections (thresholds, image size, a digest of its weights): what a policy trained with it records
  /// (SnakeTask::sensingRecord), so that it is loaded only with the same.
  virtual YAML::Node describe() const = 0;
};

/// The horizontal bearing [rad, positive left] of the ray through pixel (u, v) [px, ROS convention], in the
/// head frame, through the camera's intrinsics (cameraIntrinsics) and its mount's pitch (opticalPose).
double pixelBearing(const CameraConfig& camera, double u, double v);
/// The horizontal distance [m] along the ray through pixel (u, v) to a point at depth `depth` [m] (along the
/// optical axis, REP 118).
double pixelHorizontalDistance(const CameraConfig& camera, double u, double v, double depth);

/// Throws std::invalid_argument unless frame's width, height and buffers match `camera`.
void checkFrameMatches(const CameraFrame& frame, const CameraConfig& camera);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_PERCEPTION_GOAL_DETECTOR_H
