// The classical goal detector: the plant's green segmented by colour, its largest blob, its bearing from the
// camera's pinhole model and its range from the depth image.
#ifndef SNAKE_DDQN_RL_PERCEPTION_COLOUR_GOAL_DETECTOR_H
#define SNAKE_DDQN_RL_PERCEPTION_COLOUR_GOAL_DETECTOR_H

#include "snake_ddqn/rl/perception/goal_detector.h"

namespace snake_ddqn
{
/// The colour test and the blob's size rules of ColourGoalDetector; rgb8 bytes [0, 255].
///
/// Why these numbers: the plant is kGoalColour (0.1, 0.8, 0.2) (sim/colours.h) times the renderer's shade
/// 0.45 + 0.55 max(0, n.l), in [0.45, 1], so its pixels have green 92..204 and green / red = 8, green / blue = 4
/// at every shade (shading scales all channels alike). Every other material has green / red <= 1.5 (the blue
/// of moving obstacles) and green / blue <= 1.25, so ratios of 2 separate them with a margin either side, and
/// a green floor of 80 lies below the plant's darkest face.
struct ColourGoalDetectorConfig
{
  int min_green = 80;            ///< a goal pixel's green at least this [0, 255]
  double green_over_red = 2.0;   ///< green >= this x red [1]
  double green_over_blue = 2.0;  ///< green >= this x blue [1]
  /// Smaller blobs are not a detection [px]. The plant at 4 m (the default far) covers about 2 x 5 px.
  int min_pixels = 4;
  /// Confidence = min(1, pixels / full_confidence_pixels) [px]; 40: the plant at about 2 m.
  int full_confidence_pixels = 40;

  /// Throws ConfigError "colour_goal_detector: key '<key>': value '<v>' is invalid: expected ..." for a field
  /// out of its range or min_pixels > full_confidence_pixels.
  void validate() const;
};

/// Finds the goal as the largest 8-connected blob of plant-green pixels with at least min_pixels pixels. Its
/// bearing is that of its centroid; its range the median over its pixels of the horizontal distance along each
/// pixel's ray to its depth (the plant's near surface), plus the plant's radius (camera.plant) to reach its axis.
/// Reads rgb and depth, never labels. Known limit: anything green of another shape (a green box) that is larger
/// in the image than the plant is taken for it; shape is not looked at.
class ColourGoalDetector : public GoalDetector
{
public:
  /// Validates `config` (ConfigError).
  explicit ColourGoalDetector(const ColourGoalDetectorConfig& config = ColourGoalDetectorConfig());
  GoalDetection detect(const CameraFrame& frame, const CameraConfig& camera) const override;
  /// {kind: colour, and the config's five keys}
  YAML::Node describe() const override;
  const ColourGoalDetectorConfig& config() const { return config_; }

private:
  ColourGoalDetectorConfig config_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_PERCEPTION_COLOUR_GOAL_DETECTOR_H
