// A goal detector's labelled frames on disk: the format the data set generator writes, the trainer and the
// accuracy report read, and a lab writes for its own labelled images (docs/vision.md, "Data set format").
//
// A data set is a directory:
//   camera.yaml  the camera the frames were taken with (config/camera.yaml's keys: width, height, fov, ...)
//   labels.csv   one row per frame; a header names the columns, in any order
//   <image>      binary PPM (P6, maxval 255): the rgb8 frame, width x height of camera.yaml
//   <depth>      binary PGM (P5, maxval 65535, big-endian): depth along the optical axis in millimetres,
//                0 = no reading (nothing within range, or too near); optional (an empty cell)
// Columns: image, depth, visible (0/1), column_min, column_max, row_min, row_max (the goal's pixel box,
// inclusive; ignored when not visible) are required; bearing_deg, range_m (from the camera, ground truth),
// occlusion (the hidden fraction of the goal's pixels, [0, 1]), at_edge (0/1: the goal's box touches the image's
// left or right side), goal_pixels, green_distractors, obstacles, noise_sigma, plant_sized_green_pixels and
// head_roll_deg, head_pitch_deg are optional ("nan" or empty: unknown). Paths are relative to the directory (or
// absolute).
#ifndef SNAKE_DDQN_RL_PERCEPTION_DETECTOR_DATASET_H
#define SNAKE_DDQN_RL_PERCEPTION_DETECTOR_DATASET_H

#include <string>
#include <vector>

#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/sim/camera.h"

namespace snake_ddqn
{
/// What is known of one frame (labels.csv's row). NaN / -1: unknown.
struct DetectorLabel
{
  std::string image;  ///< path of the PPM, relative to the data set's directory
  std::string depth;  ///< path of the PGM; empty: no depth (every pixel reads +infinity)
  bool visible = false;
  PixelBox box;
  double bearing = 0.0;    ///< [rad], positive left, from the camera; NaN unknown
  double range = 0.0;      ///< horizontal distance from the camera to the plant's axis [m]; NaN unknown
  double occlusion = 0.0;  ///< [0, 1]; NaN unknown
  int at_edge = -1;        ///< 0/1; -1 unknown
  int goal_pixels = -1;
  int green_distractors = -1;
  int obstacles = -1;
  double noise_sigma = 0.0;  ///< the pixel noise's standard deviation [0, 255 units]; NaN unknown
  /// Pixels of green distractors of the plant's size (isPlantSized) the frame shows: things a camera can tell from
  /// the plant by their shape's details only (a flat top, an edge), which at a few metres are a pixel. -1 unknown.
  int plant_sized_green_pixels = -1;
  double head_roll = 0.0;   ///< the head link's roll about its axis when the frame was taken [rad]; NaN unknown
  double head_pitch = 0.0;  ///< ... and its pitch, nose up positive [rad]; NaN unknown
};

/// A data set in memory: the camera and the labels; frames are read one at a time (readDetectorFrame).
struct DetectorDataset
{
  std::string directory;
  CameraConfig camera;
  std::vector<DetectorLabel> labels;
};

/// Creates `directory` (and its parents) and writes camera.yaml and an empty labels.csv with the full header.
/// Throws std::runtime_error naming the path when it cannot.
void createDetectorDataset(const std::string& directory, const CameraConfig& camera);
/// Writes the frame's rgb as <directory>/<label.image> and, when label.depth is not empty, its depth as
/// <directory>/<label.depth>, and appends the label to labels.csv. The frame's size must match the camera's.
void appendDetectorSample(const std::string& directory, const DetectorLabel& label, const CameraFrame& frame);

/// Reads camera.yaml and labels.csv. Throws std::runtime_error naming the file, the line and the column (or key)
/// and what was expected for a missing file, an unknown or missing column, a malformed number or a box outside
/// the image.
DetectorDataset readDetectorDataset(const std::string& directory);
/// Several data sets as one: their labels in the order given (each one's in its file's order), every path made
/// absolute, the first's directory. They must have been taken with the same camera (camera.yaml's values); throws
/// std::runtime_error naming both files otherwise, and what readDetectorDataset throws. One directory: exactly
/// readDetectorDataset's.
DetectorDataset readDetectorDatasets(const std::vector<std::string>& directories);
/// Reads the label's PPM (and PGM) into a frame of the data set's camera size; its labels are empty. Throws
/// std::runtime_error naming the file and what was expected (the magic number, the size, the maxval).
CameraFrame readDetectorFrame(const DetectorDataset& dataset, const DetectorLabel& label);

/// The PPM/PGM codecs, for tests and tools. Depth [m] is stored in whole millimetres; non-finite or out of
/// (0, 65.535] m reads back as +infinity.
void writePpm(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);
void writeDepthPgm(const std::string& path, int width, int height, const std::vector<float>& depth);
std::vector<std::uint8_t> readPpm(const std::string& path, int width, int height);
std::vector<float> readDepthPgm(const std::string& path, int width, int height);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_PERCEPTION_DETECTOR_DATASET_H
