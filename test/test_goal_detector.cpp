// The classical goal detector (rl/perception): its config, hand-made frames (8-connected blobs, the largest
// wins, bearing of the centroid column), and frames the camera renders on a real SnakeWorld with the plant at
// known places: ahead, to the left, near the far range, outside the field of view, beyond far, and beside a
// green box (the known limit: the larger green blob wins). Labels are ground truth here, never the detector's input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/colours.h"
#include "snake_ddqn/sim/snake_world.h"

#include "camera_test_util.h"

namespace snake_ddqn
{
namespace
{
constexpr double kCameraX = 0.05;  // the default camera's x on a head at the origin heading +x [m]
constexpr double kDeg = M_PI / 180.0;

using test::cameraOn;
using test::worldAtOrigin;

/// One pixel's angle at the image's centre [rad]: 1 / fx.
double pixelAngle(const CameraConfig& camera)
{
  return 1.0 / cameraIntrinsics(camera).fx;
}

/// The box of the pixels labelled `label` (ground truth).
PixelBox labelBox(const CameraFrame& frame, std::uint16_t label)
{
  PixelBox box{ frame.width, -1, frame.height, -1 };
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      if (frame.labels[frame.index(u, v)] == label)
      {
        box.column_min = std::min(box.column_min, u);
        box.column_max = std::max(box.column_max, u);
        box.row_min = std::min(box.row_min, v);
        box.row_max = std::max(box.row_max, v);
      }
  return box;
}

/// Renders the plant at range `range` [m] from the camera and bearing `bearing` [rad, left positive] and detects.
GoalDetection detectPlantAt(double range, double bearing, CameraFrame& frame)
{
  auto world = worldAtOrigin();
  world->setPlant(PlantConfig(), kCameraX + range * std::cos(bearing), range * std::sin(bearing));
  world->renderCamera(cameraOn(), frame);
  return ColourGoalDetector().detect(frame, cameraOn());
}

void report(const std::string& name, double range, double bearing, const GoalDetection& d)
{
  std::cout << "[measured] " << name << ": range " << range << " m, bearing " << bearing / kDeg
            << " deg -> range error " << (d.range - range) * 100.0 << " cm, bearing error "
            << (d.bearing - bearing) / kDeg << " deg, confidence " << d.confidence << "\n";
}

TEST(ColourGoalDetectorConfig, DefaultsAndBadValues)
{
  EXPECT_NO_THROW(ColourGoalDetectorConfig().validate());
  auto error = [](ColourGoalDetectorConfig c) {
    try
    {
      c.validate();
    }
    catch (const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ColourGoalDetectorConfig c;
  c.min_green = 300;
  EXPECT_NE(error(c).find("key 'min_green': value '300'"), std::string::npos) << error(c);
  c = ColourGoalDetectorConfig();
  c.green_over_red = 0.5;
  EXPECT_NE(error(c).find("green_over_red"), std::string::npos) << error(c);
  c = ColourGoalDetectorConfig();
  c.min_pixels = 50;
  EXPECT_NE(error(c).find("key 'full_confidence_pixels': value '40' is invalid: expected at least min_pixels"),
            std::string::npos)
      << error(c);
  EXPECT_THROW(ColourGoalDetector{ c }, ConfigError);
}

// The thresholds' reasons (colour_goal_detector.h) hold: every shade of the plant passes, every other material fails.
TEST(ColourGoalDetector, ThresholdsSeparateThePlantFromEveryOtherMaterial)
{
  const ColourGoalDetectorConfig c;
  auto passes = [&](const Colour& m, double shade) {
    const double r = std::floor(255.0 * m.r * shade + 0.5), g = std::floor(255.0 * m.g * shade + 0.5),
                 b = std::floor(255.0 * m.b * shade + 0.5);
    return g >= c.min_green && g >= c.green_over_red * r && g >= c.green_over_blue * b;
  };
  for (double shade = 0.45; shade <= 1.0 + 1e-9; shade += 0.05)
  {
    EXPECT_TRUE(passes(kGoalColour, shade)) << shade;
    for (const Colour& other : { kHeadColour, kBodyColour, kStaticObstacleColour, kMovingObstacleColour,
                                 kGroundColour, kSkyColour })
      EXPECT_FALSE(passes(other, shade)) << shade;
  }
}

// A hand-made 16 x 12 frame: sky, a 2 x 3 green blob centred on column 7.5 (cx), a diagonal pair of green pixels
// (8-connected: one blob of 2), below min_pixels alone.
TEST(ColourGoalDetector, HandMadeFrameLargestEightConnectedBlob)
{
  CameraConfig camera;
  camera.width = 16;
  camera.height = 12;
  CameraFrame frame;
  frame.width = 16;
  frame.height = 12;
  frame.rgb.assign(3 * 16 * 12, 200);
  frame.depth.assign(16 * 12, std::numeric_limits<float>::infinity());
  auto paint = [&](int u, int v, float depth) {
    const std::size_t i = frame.index(u, v);
    frame.rgb[3 * i] = 20;
    frame.rgb[3 * i + 1] = 160;
    frame.rgb[3 * i + 2] = 40;
    frame.depth[i] = depth;
  };
  const ColourGoalDetector detector;
  EXPECT_FALSE(detector.detect(frame, camera).visible) << "no green";
  paint(1, 1, 1.0f);
  paint(2, 2, 1.0f);
  EXPECT_FALSE(detector.detect(frame, camera).visible) << "2 px < min_pixels 4";
  paint(3, 3, 1.0f);
  paint(4, 4, 1.0f);
  GoalDetection d = detector.detect(frame, camera);
  ASSERT_TRUE(d.visible) << "a diagonal line is one 8-connected blob";
  EXPECT_EQ(d.box.column_min, 1);
  EXPECT_EQ(d.box.column_max, 4);
  EXPECT_DOUBLE_EQ(d.confidence, 4.0 / 40.0);
  // A larger blob of 6 at columns 7-8 (centroid 7.5 = cx: bearing 0), rows 5-7, depths 2, 2, 2, 3, 3, 3.
  for (int v = 5; v <= 7; ++v)
  {
    paint(7, v, 2.0f);
    paint(8, v, 3.0f);
  }
  d = detector.detect(frame, camera);
  ASSERT_TRUE(d.visible);
  EXPECT_EQ(d.box.column_min, 7);
  EXPECT_EQ(d.box.column_max, 8);
  EXPECT_EQ(d.box.row_min, 5);
  EXPECT_EQ(d.box.row_max, 7);
  EXPECT_NEAR(d.bearing, 0.0, 1e-12);
  // Horizontal distances: depth x hypot(1, (u - cx) / fx) for u = 7, 8: the median of {2 h, 2 h, 2 h, 3 h, 3 h,
  // 3 h} is 2.5 h, plus the plant's radius.
  const double hx = std::hypot(1.0, 0.5 / cameraIntrinsics(camera).fx);
  EXPECT_NEAR(d.range, 2.5 * hx + camera.plant.radius, 1e-6);

  CameraFrame wrong = frame;
  wrong.depth.pop_back();
  EXPECT_THROW(detector.detect(wrong, camera), std::invalid_argument);
}

// Straight ahead at 1 m from the camera: bearing 0 within a pixel's angle, range within 3 cm, the box the
// plant's labelled pixels.
TEST(ColourGoalDetector, PlantStraightAheadAtOneMetre)
{
  CameraFrame frame;
  const GoalDetection d = detectPlantAt(1.0, 0.0, frame);
  ASSERT_TRUE(d.visible);
  report("ahead", 1.0, 0.0, d);
  EXPECT_NEAR(d.bearing, 0.0, pixelAngle(cameraOn()));
  EXPECT_NEAR(d.range, 1.0, 0.03);
  const PixelBox truth = labelBox(frame, kLabelGoal);
  EXPECT_EQ(d.box.column_min, truth.column_min);
  EXPECT_EQ(d.box.column_max, truth.column_max);
  EXPECT_EQ(d.box.row_min, truth.row_min);
  EXPECT_EQ(d.box.row_max, truth.row_max);
  EXPECT_EQ(d.confidence, 1.0);

  // The labels are not read: the same detection without them.
  CameraFrame unlabelled = frame;
  unlabelled.labels.assign(unlabelled.labels.size(), kLabelNone);
  const GoalDetection e = ColourGoalDetector().detect(unlabelled, cameraOn());
  EXPECT_EQ(e.bearing, d.bearing);
  EXPECT_EQ(e.range, d.range);
}

// To the left (positive, as beta) at 25 deg and 1.5 m, and to the right at -40 deg, 0.8 m: sign and value
// within a pixel's angle.
TEST(ColourGoalDetector, PlantToTheSideAtAKnownBearing)
{
  CameraFrame frame;
  GoalDetection d = detectPlantAt(1.5, 25.0 * kDeg, frame);
  ASSERT_TRUE(d.visible);
  report("left 25 deg", 1.5, 25.0 * kDeg, d);
  EXPECT_GT(d.bearing, 0.0);
  EXPECT_NEAR(d.bearing, 25.0 * kDeg, pixelAngle(cameraOn()));
  EXPECT_NEAR(d.range, 1.5, 0.03);
  EXPECT_LT(d.box.column_max, 80) << "left of the head: the image's left half";

  d = detectPlantAt(0.8, -40.0 * kDeg, frame);
  ASSERT_TRUE(d.visible);
  report("right 40 deg", 0.8, -40.0 * kDeg, d);
  EXPECT_LT(d.bearing, 0.0);
  EXPECT_NEAR(d.bearing, -40.0 * kDeg, pixelAngle(cameraOn()));
  EXPECT_NEAR(d.range, 0.8, 0.03);
}

// Near the far range (3.5 m, 4 m is far) it is still found, with a few pixels.
TEST(ColourGoalDetector, PlantNearTheFarRange)
{
  CameraFrame frame;
  const GoalDetection d = detectPlantAt(3.5, 10.0 * kDeg, frame);
  ASSERT_TRUE(d.visible);
  report("3.5 m, 10 deg", 3.5, 10.0 * kDeg, d);
  EXPECT_NEAR(d.bearing, 10.0 * kDeg, pixelAngle(cameraOn()));
  EXPECT_NEAR(d.range, 3.5, 0.05);
  EXPECT_LT(d.confidence, 1.0);
}

// Outside the field of view (60 deg left, 100 deg wide), behind, beyond far (4.5 m) or absent: not visible.
TEST(ColourGoalDetector, PlantOutOfViewOrBeyondFarIsNotVisible)
{
  CameraFrame frame;
  EXPECT_FALSE(detectPlantAt(1.0, 60.0 * kDeg, frame).visible);
  EXPECT_FALSE(detectPlantAt(1.0, 180.0 * kDeg, frame).visible);
  EXPECT_FALSE(detectPlantAt(4.5, 0.0, frame).visible);
  auto world = worldAtOrigin();
  world->renderCamera(cameraOn(), frame);
  EXPECT_FALSE(ColourGoalDetector().detect(frame, cameraOn()).visible) << "ground and sky only";
}

/// Paints obstacle 0's pixels (a static obstacle, kStaticObstacleColour) the plant's green at the same shade,
/// as if the box were green: a distractor of another shape.
void paintObstacleGreen(CameraFrame& frame)
{
  for (std::size_t i = 0; i < frame.labels.size(); ++i)
    if (frame.labels[i] == kLabelFirstObstacle)
    {
      const double shade = frame.rgb[3 * i] / (255.0 * kStaticObstacleColour.r);
      frame.rgb[3 * i] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.r * shade + 0.5));
      frame.rgb[3 * i + 1] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.g * shade + 0.5));
      frame.rgb[3 * i + 2] = static_cast<std::uint8_t>(std::floor(255.0 * kGoalColour.b * shade + 0.5));
    }
}

// A green box (0.2 m cube) beside the plant. Known limit of the classical detector, documented in
// colour_goal_detector.h and docs/vision.md: it looks at colour and size, not shape, so a green box larger in
// the image than the plant is taken for the goal. The learned detector is meant to fix this. A smaller one
// is ignored.
TEST(ColourGoalDetector, GreenBoxDistractorKnownLimit)
{
  const double plant_bearing = -15.0 * kDeg, box_bearing = 20.0 * kDeg;
  auto world = worldAtOrigin();
  world->setPlant(PlantConfig(), kCameraX + 1.5 * std::cos(plant_bearing), 1.5 * std::sin(plant_bearing));
  Obstacle box;
  box.length = box.width = box.height = 0.2;
  box.x = kCameraX + 1.0 * std::cos(box_bearing);
  box.y = 1.0 * std::sin(box_bearing);
  world->setObstacles({ box });
  CameraFrame frame;
  world->renderCamera(cameraOn(), frame);
  paintObstacleGreen(frame);
  const GoalDetection d = ColourGoalDetector().detect(frame, cameraOn());
  ASSERT_TRUE(d.visible);
  std::cout << "[measured] green box at 1 m, 20 deg beside the plant at 1.5 m, -15 deg: detected at "
            << d.bearing / kDeg << " deg, " << d.range << " m\n";
  // The known limit: the box covers more pixels than the plant and is reported in its place.
  int box_count = 0, plant_count = 0;
  for (std::uint16_t label : frame.labels)
  {
    box_count += label == kLabelFirstObstacle;
    plant_count += label == kLabelGoal;
  }
  std::cout << "[measured] green box " << box_count << " px, plant " << plant_count << " px\n";
  ASSERT_GT(box_count, plant_count);
  ASSERT_GT(plant_count, 0) << "the plant is in view too";
  EXPECT_NEAR(d.bearing, box_bearing, 2.0 * kDeg) << "the box is taken for the goal";
  const PixelBox box_pixels = labelBox(frame, kLabelFirstObstacle);
  EXPECT_EQ(d.box.column_min, box_pixels.column_min);
  EXPECT_EQ(d.box.column_max, box_pixels.column_max);

  // A small green box (5 cm) farther away is smaller in the image than the plant: the plant is found.
  box.length = box.width = box.height = 0.05;
  box.x = kCameraX + 2.5 * std::cos(box_bearing);
  box.y = 2.5 * std::sin(box_bearing);
  world->setObstacles({ box });
  world->renderCamera(cameraOn(), frame);
  paintObstacleGreen(frame);
  const GoalDetection e = ColourGoalDetector().detect(frame, cameraOn());
  ASSERT_TRUE(e.visible);
  EXPECT_NEAR(e.bearing, plant_bearing, pixelAngle(cameraOn()));
  EXPECT_NEAR(e.range, 1.5, 0.03);
}

}  // namespace
}  // namespace snake_ddqn
