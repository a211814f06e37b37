// The detectors' data sets (rl/perception): the camera's appearance options leave today's frames bit for bit and
// draw what they say; the data generator's labels on hand-placed scenes; the file format's round trip; bad files
// give errors naming the file, the line, the column and what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "snake_ddqn/rl/perception/detector_accuracy.h"
#include "snake_ddqn/rl/perception/detector_dataset.h"
#include "snake_ddqn/rl/perception/detector_scenes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_simulator.h"
#include "snake_ddqn/sim/snake_world.h"

#include "camera_test_util.h"
#include "config_test_util.h"

namespace snake_ddqn
{
namespace
{
namespace fs = std::filesystem;
constexpr double kCameraX = 0.05;  // the default camera's x on a head at the origin heading +x [m]
constexpr double kDeg = M_PI / 180.0;

using test::cameraOn;
using test::worldAtOrigin;

/// A fresh empty directory under the test's temporary directory.
std::string scratch(const std::string& name)
{
  const fs::path dir =
      fs::temp_directory_path() / ("snake_detector_dataset_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

/// A fresh empty data set of the default camera at width x height px, in scratch(name).
std::string emptyDataset(const std::string& name, int width, int height)
{
  const std::string dir = scratch(name);
  test::createEmptyDetectorDataset(dir, width, height);
  return dir;
}


// With the default appearance, the frame is the one of the overload without it, byte for byte: a world with the
// snake, a static and a moving obstacle and the plant, rendered twice in this process.
TEST(CameraAppearance, DefaultDrawsTodaysFrameBitForBit)
{
  auto world = worldAtOrigin();
  Obstacle moving = test::boxOfHeight(1.5, 0.6, 0.2, 0.3, 0.4);
  moving.motion = ObstacleMotion::SEGMENT;
  moving.to_x = 1.5;
  moving.to_y = -0.6;
  moving.speed = 0.1;
  Obstacle post = test::boxOfHeight(2.5, -0.8, 0.2, 0.2, 0.5);
  post.shape = ObstacleShape::CYLINDER;
  world->setObstacles({ test::boxOfHeight(1.0, 0.3, 0.3, 0.2, 0.3), moving, post });
  world->setPlant(PlantConfig(), 2.0, 0.2);
  CameraFrame today, with_default;
  world->renderCamera(cameraOn(), today);
  world->renderCamera(cameraOn(), CameraAppearance(), with_default);
  EXPECT_EQ(today.rgb, with_default.rgb);
  EXPECT_EQ(today.labels, with_default.labels);
  ASSERT_EQ(today.depth.size(), with_default.depth.size());
  for (std::size_t i = 0; i < today.depth.size(); ++i)
    ASSERT_EQ(std::memcmp(&today.depth[i], &with_default.depth[i], sizeof(float)), 0) << i;
}

// A green box distractor 2 m ahead is drawn at the image's centre (the camera 0.03 m above ground sees its front
// face, 0.2 m tall, at the horizon row), labelled kLabelDistractor, in its own colour times the shade; the ground
// takes the appearance's colour; a bad colour is refused naming its key.
TEST(CameraAppearance, DrawsDistractorsGroundAndLight)
{
  auto world = worldAtOrigin();
  CameraAppearance a;
  a.ground = Colour{ 0.2, 0.2, 0.6 };
  a.ambient = 1.0;
  a.diffuse = 0.0;  // every surface at shade 1: the colours as given
  Distractor d;
  d.x = kCameraX + 2.0;
  d.colour = Colour{ 0.0, 1.0, 0.0 };
  a.distractors.push_back(d);
  CameraFrame frame;
  world->renderCamera(cameraOn(), a, frame);
  const std::size_t centre = frame.index(80, 60);
  EXPECT_EQ(frame.labels[centre], kLabelDistractor);
  EXPECT_EQ(frame.rgb[3 * centre], 0);
  EXPECT_EQ(frame.rgb[3 * centre + 1], 255);
  EXPECT_NEAR(frame.depth[centre], 2.0 - d.length / 2, 1e-6);  // its front face, along the optical axis
  const std::size_t ground = frame.index(80, 119);  // the bottom row sees the ground near the head
  ASSERT_EQ(frame.labels[ground], kLabelGround);
  EXPECT_EQ(frame.rgb[3 * ground], 51);       // 0.2 x 255
  EXPECT_EQ(frame.rgb[3 * ground + 2], 153);  // 0.6 x 255

  a.goal.g = 1.5;
  EXPECT_NE(test::exceptionMessageOf([&] { world->renderCamera(cameraOn(), a, frame); })
                .find("camera_appearance: key 'goal.g': value '1.5' is invalid: expected a colour channel in [0, 1]"),
            std::string::npos);
}

// The plant 2 m straight ahead, nothing else: visible, range 2 m and bearing 0 from the camera, its box
// symmetric about the centre column 79.5 (the rays of columns 79 - k and 80 + k mirror each other), no
// occlusion, not at the edge. A box whose side lies on the camera's axis (y from 0 to 0.5 m) 1 m ahead hides
// the plant's left half in the image (columns up to 79): occlusion 0.5, box unchanged as the label image sees it
// only on the right.
TEST(DetectorScenes, LabelsOfHandPlacedScenes)
{
  auto world = worldAtOrigin();
  const CameraConfig camera = cameraOn();
  DetectorScene scene;
  scene.has_plant = true;
  scene.plant_x = kCameraX + 2.0;
  scene.plant_y = 0.0;
  std::mt19937_64 rng(1);
  CameraFrame frame;
  DetectorLabel label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_TRUE(label.visible);
  // The head rests within a few 1e-8 m of the origin (Bullet's single-precision transforms): 1e-6 m and rad.
  EXPECT_NEAR(label.range, 2.0, 1e-6);
  EXPECT_NEAR(label.bearing, 0.0, 1e-6);
  EXPECT_EQ(label.box.column_min + label.box.column_max, 159);
  EXPECT_NEAR(label.occlusion, 0.0, 1e-12);
  EXPECT_EQ(label.at_edge, 0);
  EXPECT_GT(label.goal_pixels, 20);
  const int whole = label.goal_pixels;

  scene.obstacles = { test::boxOfHeight(kCameraX + 1.0, 0.25, 0.1, 0.5, 0.6) };
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_EQ(label.obstacles, 1);
  EXPECT_EQ(label.goal_pixels * 2, whole);
  EXPECT_NEAR(label.occlusion, 0.5, 1e-12);
  EXPECT_EQ(label.box.column_min, 80);

  // At 20 deg to the left the plant's bearing is 20 deg; past the field of view's side (55 deg), not visible.
  scene.obstacles.clear();
  scene.plant_x = kCameraX + 1.5 * std::cos(20 * kDeg);
  scene.plant_y = 1.5 * std::sin(20 * kDeg);
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_NEAR(label.bearing, 20 * kDeg, 1e-6);
  EXPECT_NEAR(label.range, 1.5, 1e-6);
  EXPECT_LT(label.box.column_max, 80);  // left of the centre
  scene.plant_x = kCameraX + 1.5 * std::cos(60 * kDeg);
  scene.plant_y = 1.5 * std::sin(60 * kDeg);
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_FALSE(label.visible);
  EXPECT_EQ(label.goal_pixels, 0);
}

// Plant-sized (the plant: radius 0.06 m, 0.3 m tall): height 0.2-0.4 m and width across the line of sight
// 0.06-0.18 m. A box 0.2 m long and 0.1 m wide 2 m straight ahead shows its 0.1 m side when its length points at
// the camera (yaw 0) and its 0.2 m side turned by 90 deg.
TEST(DetectorScenes, PlantSizedByHand)
{
  const PlantConfig plant;
  Distractor post;
  post.shape = DistractorShape::CYLINDER;
  post.x = kCameraX + 2.0;
  post.radius = 0.06;
  post.height = 0.3;
  EXPECT_TRUE(isPlantSized(post, plant, kCameraX));
  post.radius = 0.02;  // 0.04 m wide: thinner than half the plant
  EXPECT_FALSE(isPlantSized(post, plant, kCameraX));
  post.radius = 0.1;  // a barrel 0.2 m wide
  EXPECT_FALSE(isPlantSized(post, plant, kCameraX));
  post.radius = 0.06;
  post.height = 0.15;
  EXPECT_FALSE(isPlantSized(post, plant, kCameraX));
  Distractor sphere = post;
  sphere.shape = DistractorShape::SPHERE;
  EXPECT_FALSE(isPlantSized(sphere, plant, kCameraX));
  Distractor box = post;
  box.shape = DistractorShape::BOX;
  box.length = 0.2;
  box.width = 0.1;
  box.height = 0.3;
  box.yaw = 0.0;
  EXPECT_TRUE(isPlantSized(box, plant, kCameraX));
  box.yaw = M_PI / 2;
  EXPECT_FALSE(isPlantSized(box, plant, kCameraX));
  box.x = kCameraX;  // 2 m to the left: now the length lies across the line of sight at yaw 0
  box.y = 2.0;
  box.yaw = 0.0;
  EXPECT_FALSE(isPlantSized(box, plant, kCameraX));
}

// plant_sized_green_pixels counts the pixels of the scene's plant-sized green distractors in view: a post alone
// 2 m ahead is every distractor pixel of the frame; a sphere beside it adds none; hidden behind a box, none.
TEST(DetectorScenes, PlantSizedGreenPixels)
{
  auto world = worldAtOrigin();
  const CameraConfig camera = cameraOn();
  DetectorScene scene;
  Distractor post;
  post.shape = DistractorShape::CYLINDER;
  post.x = kCameraX + 2.0;
  post.radius = 0.06;
  post.height = 0.3;
  scene.appearance.distractors = { post };
  scene.plant_sized_green = { 0 };
  std::mt19937_64 rng(1);
  CameraFrame frame;
  DetectorLabel label = renderDetectorScene(*world, camera, scene, rng, frame);
  const int post_pixels = static_cast<int>(std::count(frame.labels.begin(), frame.labels.end(), kLabelDistractor));
  EXPECT_GT(post_pixels, 20);
  EXPECT_EQ(label.plant_sized_green_pixels, post_pixels);

  Distractor sphere;
  sphere.shape = DistractorShape::SPHERE;
  sphere.x = kCameraX + 2.0;
  sphere.y = 0.6;
  sphere.radius = 0.15;
  scene.appearance.distractors.push_back(sphere);
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_GT(std::count(frame.labels.begin(), frame.labels.end(), kLabelDistractor), post_pixels);
  EXPECT_EQ(label.plant_sized_green_pixels, post_pixels);

  scene.obstacles = { test::boxOfHeight(kCameraX + 1.0, 0.0, 0.1, 0.6, 0.6) };
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_EQ(label.plant_sized_green_pixels, 0);
  scene.plant_sized_green.clear();  // none listed: none counted, and none rendered again
  scene.obstacles.clear();
  label = renderDetectorScene(*world, camera, scene, rng, frame);
  EXPECT_EQ(label.plant_sized_green_pixels, 0);
}

// A scene drawn for a head at the origin, moved with the head to (2, 3) heading 90 deg: a point 1 m ahead is then
// at (2, 4), a box's yaw turns with it.
TEST(DetectorScenes, SceneAtHeadPoseByHand)
{
  DetectorScene rest;
  rest.has_plant = true;
  rest.plant_x = 1.0;
  rest.plant_y = 0.0;
  rest.obstacles = { test::boxOfHeight(0.0, -0.5, 0.2, 0.1, 0.3) };
  Distractor box;
  box.x = 2.0;
  box.yaw = 0.25;
  rest.appearance.distractors = { box };
  const DetectorScene moved = sceneAtHeadPose(rest, 2.0, 3.0, M_PI / 2);
  EXPECT_NEAR(moved.plant_x, 2.0, 1e-12);
  EXPECT_NEAR(moved.plant_y, 4.0, 1e-12);
  EXPECT_NEAR(moved.obstacles[0].x, 2.5, 1e-12);  // 0.5 m to the head's right: +x when it heads +y
  EXPECT_NEAR(moved.obstacles[0].y, 3.0, 1e-12);
  EXPECT_NEAR(moved.obstacles[0].yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(moved.appearance.distractors[0].x, 2.0, 1e-12);
  EXPECT_NEAR(moved.appearance.distractors[0].y, 5.0, 1e-12);
  EXPECT_NEAR(moved.appearance.distractors[0].yaw, 0.25 + M_PI / 2, 1e-12);
}

// After a serpentine action the head stands elsewhere and turned; the plant placed 2 m ahead of the
// camera in the scene's frame is then 2 m ahead of where the camera is, bearing 0 (the label's planar geometry),
// and seen. At rest the head is level.
TEST(DetectorScenes, FramesTakenInTheGait)
{
  const RunConfig run = test::defaultTerrainRun();
  SnakeSimulator simulator(run.snake, run.gaits, run.terrain);
  const CameraConfig camera = cameraOn();
  DetectorScene scene;
  scene.has_plant = true;
  scene.plant_x = kCameraX + 2.0;
  std::mt19937_64 rng(1);
  CameraFrame frame;
  DetectorLabel label = renderDetectorScene(simulator.world(), camera, scene, rng, frame);
  EXPECT_NEAR(label.head_roll, 0.0, 1e-3);
  EXPECT_NEAR(label.head_pitch, 0.0, 1e-3);
  auto groundInRow30 = [&] {
    int count = 0;
    for (int u = 0; u < frame.width; ++u)
      count += frame.labels[frame.index(u, 30)] == kLabelGround ? 1 : 0;
    return count;
  };
  EXPECT_EQ(groundInRow30(), 0);  // level: row 30 of 120 is above the horizon

  simulator.reset(0.0, 0.0, 0.0);
  ASSERT_TRUE(simulator.executeAction(Gait::LEFT_SERPENTINE));
  const SnakeWorld& world = simulator.world();
  EXPECT_GT(std::hypot(world.headX(), world.headY()), 0.05);
  label = renderDetectorSceneAsPosed(simulator.world(), camera,
                                     sceneAtHeadPose(scene, world.headX(), world.headY(), world.headYaw()), rng, frame);
  EXPECT_TRUE(label.visible);
  EXPECT_NEAR(label.bearing, 0.0, 1e-9);
  EXPECT_NEAR(label.range, 2.0, 1e-9);
  EXPECT_TRUE(std::isfinite(label.head_roll));
  std::cout << "[measured] after a left serpentine action the head rolls " << label.head_roll / kDeg
            << " deg, pitches " << label.head_pitch / kDeg << " deg\n";

  // The rectilinear gait's vertical wave leaves the head pitched: nose down, the camera looking at the ground,
  // so the horizon (the ground's far edge) moves up the image.
  simulator.reset(0.0, 0.0, 0.0);
  ASSERT_TRUE(simulator.executeAction(Gait::RECTILINEAR));
  scene.has_plant = false;
  label = renderDetectorSceneAsPosed(simulator.world(), camera,
                                     sceneAtHeadPose(scene, world.headX(), world.headY(), world.headYaw()), rng, frame);
  std::cout << "[measured] after a rectilinear action the head pitches " << label.head_pitch / kDeg << " deg\n";
  EXPECT_LT(label.head_pitch, -10.0 * kDeg);
  EXPECT_GT(groundInRow30(), frame.width / 2);
}

// The same seed gives the same scenes; the two splits never share a ground pattern, a light range or a distractor
// kind (train: cubes, spheres, posts; held out: barrels, slabs).
TEST(DetectorScenes, SeededAndSplitsDisjoint)
{
  const CameraConfig camera = cameraOn();
  std::mt19937_64 a(7), b(7), c(7);
  for (int i = 0; i < 200; ++i)
  {
    const DetectorScene train = randomDetectorScene(DetectorSplit::TRAIN, camera, a);
    const DetectorScene again = randomDetectorScene(DetectorSplit::TRAIN, camera, b);
    const DetectorScene held = randomDetectorScene(DetectorSplit::HELD_OUT, camera, c);
    EXPECT_EQ(train.plant_x, again.plant_x);
    EXPECT_EQ(train.appearance.ground.r, again.appearance.ground.r);
    EXPECT_TRUE(train.appearance.ground_pattern == GroundPattern::PLAIN ||
                train.appearance.ground_pattern == GroundPattern::CHECKER);
    EXPECT_TRUE(held.appearance.ground_pattern == GroundPattern::STRIPES ||
                held.appearance.ground_pattern == GroundPattern::MOTTLED);
    EXPECT_GE(train.appearance.ambient, 0.35);
    EXPECT_LE(train.appearance.ambient, 0.55);
    EXPECT_TRUE(held.appearance.ambient < 0.35 || held.appearance.ambient > 0.55);
    for (const Distractor& d : train.appearance.distractors)
    {
      if (d.shape == DistractorShape::CYLINDER)
      {
        EXPECT_LE(d.radius, 0.08);  // posts, never barrels
      }
      if (d.shape == DistractorShape::BOX)
      {
        EXPECT_GE(std::min(d.length, d.width), 0.08 * 0.8);  // cubes, never slabs
      }
    }
    for (const DetectorScene* scene : { &train, &held })
      for (std::size_t k : scene->plant_sized_green)
      {
        ASSERT_LT(k, scene->appearance.distractors.size());
        EXPECT_TRUE(isPlantSized(scene->appearance.distractors[k], camera.plant, kCameraX));
      }
    for (const Distractor& d : held.appearance.distractors)
    {
      EXPECT_NE(d.shape, DistractorShape::SPHERE);  // barrels and slabs only
      if (d.shape == DistractorShape::CYLINDER)
      {
        EXPECT_GE(d.radius, 0.1);
      }
      if (d.shape == DistractorShape::BOX)
      {
        EXPECT_LE(d.width, 0.06);
      }
    }
  }
}

// Written and read back: the rgb byte for byte, depth to the millimetre (+infinity stays), every label field.
TEST(DetectorDataset, RoundTrip)
{
  const std::string dir = emptyDataset("round_trip", 16, 8);
  CameraFrame frame;
  frame.width = 16;
  frame.height = 8;
  for (int i = 0; i < 16 * 8 * 3; ++i)
    frame.rgb.push_back(static_cast<std::uint8_t>(i * 7));
  for (int i = 0; i < 16 * 8; ++i)
    frame.depth.push_back(i == 5 ? std::numeric_limits<float>::infinity() : 0.25f + 0.0123f * i);
  DetectorLabel label;
  label.image = "images/a.ppm";
  label.depth = "depth/a.pgm";
  label.visible = true;
  label.box = PixelBox{ 2, 5, 1, 7 };
  label.bearing = 12.5 * kDeg;
  label.range = 1.75;
  label.occlusion = 0.25;
  label.at_edge = 1;
  label.goal_pixels = 9;
  label.green_distractors = 2;
  label.obstacles = 1;
  label.noise_sigma = 3.5;
  label.plant_sized_green_pixels = 17;
  label.head_roll = -12.5 * kDeg;
  label.head_pitch = 3.25 * kDeg;
  appendDetectorSample(dir, label, frame);
  const DetectorDataset read = readDetectorDataset(dir);
  EXPECT_EQ(read.camera.width, 16);
  EXPECT_EQ(read.camera.height, 8);
  ASSERT_EQ(read.labels.size(), 1u);
  const DetectorLabel& r = read.labels[0];
  EXPECT_EQ(r.image, label.image);
  EXPECT_EQ(r.depth, label.depth);
  EXPECT_TRUE(r.visible);
  EXPECT_EQ(r.box.column_min, 2);
  EXPECT_EQ(r.box.column_max, 5);
  EXPECT_EQ(r.box.row_min, 1);
  EXPECT_EQ(r.box.row_max, 7);
  EXPECT_NEAR(r.bearing, label.bearing, 1e-6);
  EXPECT_DOUBLE_EQ(r.range, 1.75);
  EXPECT_DOUBLE_EQ(r.occlusion, 0.25);
  EXPECT_EQ(r.at_edge, 1);
  EXPECT_EQ(r.goal_pixels, 9);
  EXPECT_EQ(r.green_distractors, 2);
  EXPECT_EQ(r.obstacles, 1);
  EXPECT_DOUBLE_EQ(r.noise_sigma, 3.5);
  EXPECT_EQ(r.plant_sized_green_pixels, 17);
  EXPECT_NEAR(r.head_roll, -12.5 * kDeg, 1e-6);
  EXPECT_NEAR(r.head_pitch, 3.25 * kDeg, 1e-6);
  const CameraFrame back = readDetectorFrame(read, r);
  EXPECT_EQ(back.rgb, frame.rgb);
  for (std::size_t i = 0; i < frame.depth.size(); ++i)
  {
    if (i == 5)
    {
      EXPECT_EQ(back.depth[i], std::numeric_limits<float>::infinity());
    }
    else
    {
      EXPECT_NEAR(back.depth[i], frame.depth[i], 0.0005 + 1e-6) << i;
    }
  }
  fs::remove_all(dir);
}

// A lab's minimal file: only the required columns, in another order, no depth; unknown fields read as unknown.
TEST(DetectorDataset, MinimalLabFile)
{
  const std::string dir = emptyDataset("minimal", 8, 8);
  writePpm(dir + "/x.ppm", 8, 8, std::vector<std::uint8_t>(8 * 8 * 3, 10));
  std::ofstream(dir + "/labels.csv") << "visible,image,depth,row_min,row_max,column_min,column_max\n0,x.ppm,,0,0,0,0\n";
  const DetectorDataset read = readDetectorDataset(dir);
  ASSERT_EQ(read.labels.size(), 1u);
  EXPECT_FALSE(read.labels[0].visible);
  EXPECT_TRUE(std::isnan(read.labels[0].range));
  EXPECT_EQ(read.labels[0].goal_pixels, -1);
  EXPECT_EQ(read.labels[0].plant_sized_green_pixels, -1);
  const CameraFrame frame = readDetectorFrame(read, read.labels[0]);
  EXPECT_EQ(frame.depth[0], std::numeric_limits<float>::infinity());
  fs::remove_all(dir);
}

// Two sets read as one: the first's two frames, then the second's one (a lab's file without the head columns
// beside one with them), each frame read back with its own pixels; a set of another camera size is refused,
// naming its camera.yaml.
TEST(DetectorDataset, SeveralSetsReadAsOne)
{
  const std::string first = emptyDataset("several_first", 8, 8), second = emptyDataset("several_second", 8, 8);
  CameraFrame frame;
  frame.width = 8;
  frame.height = 8;
  frame.depth.assign(64, 1.5f);
  for (std::uint8_t shade : { 10, 20 })
  {
    frame.rgb.assign(8 * 8 * 3, shade);
    DetectorLabel label;
    label.image = "images/" + std::to_string(shade) + ".ppm";
    label.depth = "depth/" + std::to_string(shade) + ".pgm";
    label.head_pitch = -37.0 * kDeg;
    appendDetectorSample(first, label, frame);
  }
  writePpm(second + "/x.ppm", 8, 8, std::vector<std::uint8_t>(8 * 8 * 3, 30));
  std::ofstream(second + "/labels.csv") << "image,depth,visible,column_min,column_max,row_min,row_max\n"
                                        << "x.ppm,,1,1,2,0,1\n";
  const DetectorDataset read = readDetectorDatasets({ first, second });
  EXPECT_EQ(read.directory, first);
  EXPECT_EQ(read.camera.width, 8);
  ASSERT_EQ(read.labels.size(), 3u);
  EXPECT_EQ(read.labels[0].image, (fs::absolute(first) / "images/10.ppm").string());
  EXPECT_EQ(read.labels[2].image, (fs::absolute(second) / "x.ppm").string());
  EXPECT_TRUE(read.labels[2].depth.empty());
  EXPECT_NEAR(read.labels[1].head_pitch, -37.0 * kDeg, 1e-6);
  EXPECT_TRUE(std::isnan(read.labels[2].head_pitch));
  EXPECT_TRUE(read.labels[2].visible);
  const std::uint8_t shades[] = { 10, 20, 30 };
  for (std::size_t i = 0; i < 3; ++i)
  {
    const CameraFrame back = readDetectorFrame(read, read.labels[i]);
    EXPECT_EQ(back.rgb, std::vector<std::uint8_t>(8 * 8 * 3, shades[i])) << i;
    if (i < 2)
      EXPECT_NEAR(back.depth[0], 1.5f, 1e-6) << i;
    else
      EXPECT_EQ(back.depth[0], std::numeric_limits<float>::infinity());
  }
  const DetectorDataset one = readDetectorDatasets({ second });
  EXPECT_EQ(one.labels[0].image, "x.ppm");

  const std::string other = emptyDataset("several_other", 16, 8);
  try
  {
    readDetectorDatasets({ first, other });
    ADD_FAILURE() << "expected the other camera refused";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(other + "/camera.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the same camera"), std::string::npos) << e.what();
  }
  for (const std::string& dir : { first, second, other })
    fs::remove_all(dir);
}

/// Sees the goal at columns 2-3 when the frame's first pixel is bright red, else nothing.
class RedCornerDetector : public GoalDetector
{
public:
  GoalDetection detect(const CameraFrame& frame, const CameraConfig&) const override
  {
    GoalDetection d;
    d.visible = frame.rgb[0] >= 128;
    d.box = PixelBox{ 2, 3, 0, 1 };
    d.confidence = 1.0;
    return d;
  }
  YAML::Node describe() const override { return YAML::Node(); }
};

// Four frames without the goal (a plant-sized green distractor in view and detected; none in view, not detected;
// unknown, detected; 2 px of one, fewer than in view, detected) and two with it (detected on the goal at columns
// 1-4, the head pitched; detected beside it at 6-7): the false-detection rows, the tilted-head row and each
// frame's outcome, by hand.
TEST(DetectorAccuracy, FalseDetectionsByPlantSizedDistractors)
{
  const std::string dir = emptyDataset("accuracy", 8, 8);
  struct Row
  {
    bool red;
    bool visible;
    int column_min, column_max;
    int plant_sized_green_pixels;
  };
  const Row rows[] = { { true, false, 0, -1, 10 }, { false, false, 0, -1, 0 }, { true, false, 0, -1, -1 },
                       { true, false, 0, -1, 2 },  { true, true, 1, 4, 0 },     { true, true, 6, 7, 0 } };
  int n = 0;
  for (const Row& row : rows)
  {
    CameraFrame frame;
    frame.width = frame.height = 8;
    frame.rgb.assign(8 * 8 * 3, 0);
    frame.rgb[0] = row.red ? 200 : 0;
    frame.depth.assign(8 * 8, 1.0f);
    DetectorLabel label;
    label.image = "f" + std::to_string(n++) + ".ppm";
    label.visible = row.visible;
    label.box = row.visible ? PixelBox{ row.column_min, row.column_max, 0, 7 } : PixelBox{};
    label.goal_pixels = row.visible ? 8 : 0;
    label.bearing = 0.0;
    label.range = 1.0;
    label.occlusion = 0.0;
    label.at_edge = 0;
    label.green_distractors = row.plant_sized_green_pixels != 0 ? 1 : 0;
    label.plant_sized_green_pixels = row.plant_sized_green_pixels;
    label.head_pitch = row.visible && row.column_min == 1 ? -37.0 * kDeg : 0.0;  // the head after a rectilinear action
    appendDetectorSample(dir, label, frame);
  }
  const DetectorDataset dataset = readDetectorDataset(dir);
  const DetectorAccuracy accuracy = measureDetector(RedCornerDetector(), dataset);
  ASSERT_EQ(accuracy.false_positives.size(), 4u);
  EXPECT_EQ(accuracy.false_positives[0].frames, 4);  // every frame without the goal
  EXPECT_EQ(accuracy.false_positives[0].detections, 3);
  EXPECT_EQ(accuracy.false_positives[1].frames, 3);  // green distractors: the first, third and fourth
  EXPECT_EQ(accuracy.false_positives[1].detections, 3);
  EXPECT_EQ(accuracy.false_positives[2].frames, 1);  // a plant-sized one in view
  EXPECT_EQ(accuracy.false_positives[2].detections, 1);
  EXPECT_EQ(accuracy.false_positives[3].frames, 2);  // known and under 4 px: the second and the fourth
  EXPECT_EQ(accuracy.false_positives[3].detections, 1);
  ASSERT_EQ(accuracy.by_condition.size(), 8u);
  EXPECT_EQ(accuracy.by_condition[7].frames, 1);  // head tilted: the frame with the goal at columns 1-4
  EXPECT_EQ(accuracy.by_condition[7].on_goal, 1);
  ASSERT_EQ(accuracy.frames.size(), 6u);
  const char* outcomes[] = { "false", "none", "false", "false", "on_goal", "elsewhere" };
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(accuracy.frames[i].outcome, outcomes[i]) << i;
  const std::string csv = frameOutcomesCsv(accuracy, dataset);
  EXPECT_NE(csv.find("f0.ppm,0,0,1.000,1,10,false,1.000,2,3,0,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("f1.ppm,0,0,1.000,0,0,none,,,,,,,\n"), std::string::npos) << csv;
  fs::remove_all(dir);
}

// Bad files: each error names the file, where, and what was expected.
TEST(DetectorDataset, BadInputGivesClearErrors)
{
  const std::string dir = scratch("bad");
  EXPECT_NE(test::exceptionMessageOf([&] { readDetectorDataset(dir); }).find(dir + "/camera.yaml: missing"), std::string::npos);
  CameraConfig camera = cameraOn();
  camera.width = 8;
  camera.height = 8;
  createDetectorDataset(dir, camera);
  auto csv = [&](const std::string& text) {
    std::ofstream(dir + "/labels.csv") << text;
    return test::exceptionMessageOf([&] { readDetectorDataset(dir); });
  };
  EXPECT_NE(csv("image,depth,column_min,column_max,row_min,row_max\n").find("line 1: column 'visible' is missing"),
            std::string::npos);
  EXPECT_NE(csv("image,depth,visible,column_min,column_max,row_min,row_max,colour\n")
                .find("line 1: column 'colour' is unknown: expected one of image,depth,visible"),
            std::string::npos);
  EXPECT_NE(csv("image,depth,visible,column_min,column_max,row_min,row_max\nx.ppm,,1,2,3,x,4\n")
                .find(dir + "/labels.csv: line 2: column 'row_min': value 'x' is invalid: expected an integer"),
            std::string::npos);
  EXPECT_NE(csv("image,depth,visible,column_min,column_max,row_min,row_max\nx.ppm,,2,0,0,0,0\n")
                .find("column 'visible': value '2' is invalid: expected 0 or 1"),
            std::string::npos);
  EXPECT_NE(csv("image,depth,visible,column_min,column_max,row_min,row_max\nx.ppm,,1,0,8,0,0\n")
                .find("line 2: the box [0, 8] x [0, 0] is invalid: expected 0 <= min <= max < 8 (columns)"),
            std::string::npos);
  EXPECT_NE(csv("image,depth,visible,column_min,column_max,row_min,row_max\nx.ppm,,1,0\n")
                .find("line 2: 4 cells, expected 7"),
            std::string::npos);
  // A PPM of another size than camera.yaml's, a missing one, a PGM where a PPM belongs.
  writePpm(dir + "/small.ppm", 4, 4, std::vector<std::uint8_t>(4 * 4 * 3, 0));
  EXPECT_NE(test::exceptionMessageOf([&] { readPpm(dir + "/small.ppm", 8, 8); })
                .find("small.ppm: size 4 x 4 is invalid: expected 8 x 8"),
            std::string::npos);
  EXPECT_NE(test::exceptionMessageOf([&] { readPpm(dir + "/none.ppm", 8, 8); }).find("none.ppm: cannot open"), std::string::npos);
  writeDepthPgm(dir + "/d.pgm", 8, 8, std::vector<float>(64, 1.0f));
  EXPECT_NE(test::exceptionMessageOf([&] { readPpm(dir + "/d.pgm", 8, 8); }).find("magic number 'P5' is invalid: expected 'P6'"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace snake_ddqn
