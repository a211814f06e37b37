// Randomised scenes for a goal detector's data sets: the plant (or none) in front of a snake at rest, with
// obstacles, distractor objects (green ones of other shapes among them), ground, light and colour variation and
// pixel noise, labelled from what the simulator knows. The training and held-out splits draw grounds, light
// and distractor kinds from disjoint sets (docs/vision.md, "Data sets").
#ifndef SNAKE_DDQN_RL_PERCEPTION_DETECTOR_SCENES_H
#define SNAKE_DDQN_RL_PERCEPTION_DETECTOR_SCENES_H

#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/sim/camera_appearance.h"
#include "snake_ddqn/sim/obstacle.h"
#include "snake_ddqn/sim/snake_world.h"

namespace snake_ddqn
{
/// TRAIN: plain and checkered grounds in hues 0-60 and 180-260 deg (saturation 0.15-0.6), light elevation
/// 50-80 deg with ambient 0.35-0.55 and diffuse 0.45-0.65, distractors cubes, spheres and posts (flat-topped
/// cylinders of radius 0.02-0.08 m). HELD_OUT: striped
/// and mottled grounds in hues 260-360 deg or grey (saturation < 0.1), light elevation 25-50 deg with ambient
/// 0.25-0.35 or 0.55-0.65 and diffuse 0.35-0.45 or 0.65-0.75, distractors wide barrels (flat-topped cylinders)
/// of radius 0.1-0.25 m and thin standing slabs. Both: the plant's green varied a little, pixel noise sigma 0-10,
/// obstacles.
enum class DetectorSplit
{
  TRAIN,
  HELD_OUT,
};
/// "train" | "held_out"; throws std::invalid_argument naming the value and the choices otherwise.
DetectorSplit detectorSplitFromName(const std::string& name);

/// One scene: what the world holds and how it is drawn. The snake's head is at the origin heading +x.
struct DetectorScene
{
  bool has_plant = false;
  double plant_x = 0.0, plant_y = 0.0;  ///< [m]
  std::vector<Obstacle> obstacles;      ///< static, drawn in `appearance`'s obstacle colour
  CameraAppearance appearance;
  double noise_sigma = 0.0;  ///< Gaussian pixel noise per channel [0, 255 units]
  int green_distractors = 0;
  std::vector<std::size_t> plant_sized_green;  ///< indices into appearance.distractors: green and isPlantSized
};

/// Whether distractor `d`, seen from (camera_x, 0), has the plant's size: its silhouette's height within 2/3-4/3 of
/// the plant's (cap included) and its width across the line of sight within 1/2-3/2 of the plant's diameter. A
/// sphere is as wide as it is tall, so never.
bool isPlantSized(const Distractor& d, const PlantConfig& plant, double camera_x);

/// Draws a scene of `split` for `camera`. The plant is present with probability 0.7, at 0.25-4.2 m from the
/// camera and within 5 deg beyond the field of view's sides (so some frames show it at the image's edge or not
/// at all); 0-3 distractors, each green with probability 0.5; 0-2 obstacles, one of them between the camera and
/// the plant with probability 0.3 (partial occlusion).
DetectorScene randomDetectorScene(DetectorSplit split, const CameraConfig& camera, std::mt19937_64& rng);

/// `rest` (drawn for a head at the origin heading +x) moved with the head to (head_x, head_y) [m] heading
/// head_yaw [rad]: the plant, obstacles and distractors keep their places and headings relative to the head.
DetectorScene sceneAtHeadPose(const DetectorScene& rest, double head_x, double head_y, double head_yaw);

/// Renders `scene` in `world` (reset to a snake at rest with its head at the origin heading +x; the world's
/// obstacles and plant are replaced) into `frame`: renderDetectorSceneAsPosed after the reset.
DetectorLabel renderDetectorScene(SnakeWorld& world, const CameraConfig& camera, const DetectorScene& scene,
                                  std::mt19937_64& rng, CameraFrame& frame);
/// Renders `scene` in `world` with the snake as it stands (e.g. after a gait; the world's obstacles and plant
/// are replaced) into `frame`, adds the pixel noise from `rng` and labels it: visible and
/// the box from the label image's goal pixels, bearing and range from the plant's and the camera's positions,
/// occlusion from a second rendering of the plant alone, plant_sized_green_pixels from one without the scene's
/// plant-sized green distractors (only when it has some), head_roll and head_pitch from the head link. The label's image and
/// depth paths are left empty.
DetectorLabel renderDetectorSceneAsPosed(SnakeWorld& world, const CameraConfig& camera, const DetectorScene& scene,
                                         std::mt19937_64& rng, CameraFrame& frame);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_PERCEPTION_DETECTOR_SCENES_H
