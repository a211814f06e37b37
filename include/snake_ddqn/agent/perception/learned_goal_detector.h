// The learned goal detector: a small convolutional network (libtorch, behind a pimpl so that this header stays
// torch-free) that finds the plant in a camera's rgb and depth images by its shape, size and colour, trained on frames the
// simulator renders (or a lab's own labelled images) by trainLearnedGoalDetector.
#ifndef SNAKE_DDQN_AGENT_PERCEPTION_LEARNED_GOAL_DETECTOR_H
#define SNAKE_DDQN_AGENT_PERCEPTION_LEARNED_GOAL_DETECTOR_H

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/rl/perception/goal_detector.h"

namespace snake_ddqn
{
/// The network's output grid: one cell per kDetectorCellPixels x kDetectorCellPixels pixels of the image.
constexpr int kDetectorCellPixels = 8;

/// Sees the rgb image and the depth image (depth tells an object's size in metres, which a camera 3 cm above the
/// ground cannot tell from colour): per cell of an 8 x 8 pixel grid a logit that the goal's box centre lies in it,
/// the centre's place in the cell and the box's size. The detection is the cell
/// with the highest logit if its probability reaches the threshold; its bearing that of the box's centre
/// (pixelBearing); its range the horizontal distance (pixelHorizontalDistance) at the 25th percentile of the
/// finite depths in the box's middle third of columns (the plant's stem, nearer than what is behind it) plus
/// the plant's radius; NaN without depth. Inference is deterministic (no dropout, eval mode, one thread is
/// enough: about 2 ms a 160 x 120 frame).
class LearnedGoalDetector : public GoalDetector
{
public:
  /// An untrained network for `width` x `height` images (multiples of kDetectorCellPixels), weights drawn from
  /// torch's generator seeded with `seed`. Throws std::invalid_argument for another size.
  LearnedGoalDetector(int width, int height, std::uint64_t seed);
  /// Reads a file that save() wrote. Throws std::runtime_error naming the path and what is wrong (missing,
  /// not a detector's weights).
  static LearnedGoalDetector load(const std::string& path);
  ~LearnedGoalDetector() override;
  LearnedGoalDetector(LearnedGoalDetector&&) noexcept;
  LearnedGoalDetector& operator=(LearnedGoalDetector&&) noexcept;

  /// Throws std::invalid_argument when the frame does not match `camera` (checkFrameMatches) or its size is not
  /// the network's (the message names both).
  GoalDetection detect(const CameraFrame& frame, const CameraConfig& camera) const override;
  /// {kind: learned, width, height, threshold, weights_fnv1a64: FNV-1a of the parameters' bytes, 16 hex digits}
  YAML::Node describe() const override;
  /// Writes the weights, the image size and the threshold to `path` (std::runtime_error naming it on failure).
  void save(const std::string& path) const;

  int width() const;
  int height() const;
  double threshold() const;  ///< a detection's least probability [0, 1]
  void setThreshold(double threshold);

private:
  friend struct LearnedDetectorTrainer;
  struct Impl;
  explicit LearnedGoalDetector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// How trainLearnedGoalDetector trains; validate() throws std::invalid_argument naming the field and its range.
struct LearnedDetectorTraining
{
  int epochs = 8;
  int batch_size = 32;
  double learning_rate = 2e-3;  ///< Adam's, halved for the last quarter of the epochs
  std::uint64_t seed = 1;       ///< the order of the frames and the flips
  /// Photometric augmentation, each frame drawn anew: its colours times a gain in [1 - b, 1 + b] (brighter or
  /// dimmer light) and each channel times one in [1 - c, 1 + c] (a colour cast); depth untouched. 0 and 0: none
  /// (and the same weights as without the fields).
  double brightness_jitter = 0.0;  ///< b, [0, 0.5]
  double colour_jitter = 0.0;      ///< c, [0, 0.3]
  void validate() const;
};

/// Trains `detector` on every frame of `dataset` (its camera must have the network's size), each seen once per
/// epoch in a seeded random order, half of them mirrored left-right. Frames whose goal covers 1 to 3 pixels
/// (goal_pixels) are left out: too faint to say either way. Writes one line per epoch (mean loss, seconds) to
/// `log`. Deterministic for a seed with one torch thread.
void trainLearnedGoalDetector(LearnedGoalDetector& detector, const DetectorDataset& dataset,
                              const LearnedDetectorTraining& training, std::ostream& log);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_PERCEPTION_LEARNED_GOAL_DETECTOR_H
