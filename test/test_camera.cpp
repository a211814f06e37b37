// The camera on the head: its config, the frame SnakeWorld renders (projection, depth, labels, colours, the
// field of view), the plant that only the camera sees, and the task with the camera off (today's, bit for bit)
// and on (one frame per action, the same episode).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/colours.h"

#include "camera_test_util.h"

namespace snake_ddqn
{
namespace
{
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

RunConfig runWith(const std::string& overrides)
{
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.terrain = "default";
  sources.overrides = YAML::Load(overrides);
  sources.overrides_source = "test";
  return loadRunConfig(sources);
}

/// A world of the shipped snake, straight, head at the origin heading +x: its centre 0.03 m above the ground,
/// so the default camera (on its front face) sits at (0.05, 0, 0.03) looking along +x.
std::unique_ptr<SnakeWorld> worldAtOrigin()
{
  const RunConfig run = runWith("{}");
  auto world = std::make_unique<SnakeWorld>(run.snake, run.terrain);
  world->reset(0.0, 0.0, 0.0);
  return world;
}

using test::boxOfHeight;

CameraConfig cameraOn()
{
  CameraConfig camera;
  camera.enabled = true;
  return camera;
}

int countLabel(const CameraFrame& frame, std::uint16_t label)
{
  int n = 0;
  for (std::uint16_t l : frame.labels)
    n += l == label;
  return n;
}

constexpr double kCameraZ = 0.03;  // [m]
constexpr double kCameraX = 0.05;  // [m]

TEST(CameraConfig, DefaultsAndIntrinsics)
{
  const CameraConfig camera;
  EXPECT_FALSE(camera.enabled);
  EXPECT_EQ(camera.width, 160);
  EXPECT_EQ(camera.height, 120);
  const CameraIntrinsics k = cameraIntrinsics(camera);
  // fx = (160 / 2) / tan(100 deg / 2) = 80 / 1.19175 = 67.128 px; the principal point between the middle pixels.
  EXPECT_NEAR(k.fx, 67.12797, 1e-4);
  EXPECT_EQ(k.fy, k.fx);
  EXPECT_EQ(k.cx, 79.5);
  EXPECT_EQ(k.cy, 59.5);
}

TEST(CameraConfig, BadValuesNameKeyValueAndExpectation)
{
  auto error = [](const std::string& yaml) {
    try
    {
      cameraConfigFromYaml(YAML::Load(yaml), "cam.yaml");
    }
    catch (const ConfigError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{near: 5.0, far: 4.0}").find("key 'far': value '4.0' is invalid: expected more than near"),
            std::string::npos)
      << error("{near: 5.0, far: 4.0}");
  EXPECT_NE(error("{width: 2}").find("width"), std::string::npos);
  EXPECT_NE(error("{horizontal_fov: 180}").find("horizontal_fov"), std::string::npos);
  EXPECT_NE(error("{plant: {radius: 0.2, height: 0.1}}").find("key 'height': value '0.1'"), std::string::npos);
  EXPECT_NE(error("{mount: {pich: 3}}").find("pich"), std::string::npos) << "a misspelt key is refused";
  EXPECT_NE(error("{fov: 90}").find("fov"), std::string::npos);
  EXPECT_EQ(error("{enabled: true, width: 64, height: 48, far: 3, mount: {pitch: 10}}"), "no error");
  // Read back from what it writes.
  const CameraConfig c = cameraConfigFromYaml(YAML::Load("{width: 64, mount: {pitch: 10.5}, plant: {height: 0.4}}"), "t");
  const CameraConfig d = cameraConfigFromYaml(cameraConfigToYaml(c), "t");
  EXPECT_EQ(d.width, 64);
  EXPECT_EQ(d.mount.pitch, 10.5);
  EXPECT_EQ(d.plant.height, 0.4);
}

// The optical frame on the head: z forward pitched down, x right, y down; the quaternion and the URDF angles
// are the same rotation.
TEST(CameraConfig, TheOpticalPoseIsRep103PitchedDown)
{
  CameraMountConfig mount;
  mount.pitch = 30.0;
  const OpticalPose pose = opticalPose(mount);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const auto& r = pose.rotation;
  EXPECT_NEAR(r[0][2], c, 1e-12);  // z (forward) in the head frame: (cos, 0, -sin)
  EXPECT_NEAR(r[2][2], -s, 1e-12);
  EXPECT_NEAR(r[1][0], -1.0, 1e-12);  // x: the head's right
  EXPECT_NEAR(r[2][1], -c, 1e-12);    // y: down
  const std::array<double, 4> q = pose.quaternion();
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
  // q rotates the optical z onto the third column.
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  EXPECT_NEAR(2 * (x * z + w * y), r[0][2], 1e-12);
  EXPECT_NEAR(2 * (y * z - w * x), r[1][2], 1e-12);
  EXPECT_NEAR(1 - 2 * (x * x + y * y), r[2][2], 1e-12);
  const std::array<double, 3> rpy = pose.rpy();
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  // Rz(yaw) Ry(pitch) Rx(roll), its third column.
  EXPECT_NEAR(cy * sp * cr + sy * sr, r[0][2], 1e-12);
  EXPECT_NEAR(sy * sp * cr - cy * sr, r[1][2], 1e-12);
  EXPECT_NEAR(cp * cr, r[2][2], 1e-12);
}

// A box whose near face is 1 m straight ahead of the camera (x = 1.05), 0.4 m wide, 0.3 m tall: every pixel on
// the face reads depth 1 m (the face is perpendicular to the optical axis), is labelled obstacle 0, and the
// face's edges fall where the pinhole puts them: column u = fx x / z + cx, row v = fy y / z + cy (optical
// frame, x right, y down). Left edge y = +0.2 m: u = 79.5 - 67.128 * 0.2 = 66.07, so column 66 misses and 67
// hits; right edge u = 92.93 (92 hits, 93 misses); top z = 0.3 m, 0.27 m above the camera: v = 59.5 -
// 67.128 * 0.27 = 41.38 (row 41 sees the sky, 42 the box).
TEST(CameraFrame, ABoxStraightAheadIsAtTheHandComputedPixelsAndDepth)
{
  auto world = worldAtOrigin();
  Obstacle far_post = boxOfHeight(3.0, 1.2, 0.2, 0.2, 0.5);  // obstacle 1: ahead, to the left
  world->setObstacles({ boxOfHeight(1.05 + 0.1, 0.0, 0.2, 0.4, 0.3), far_post });
  CameraFrame frame;
  world->renderCamera(cameraOn(), frame);
  ASSERT_EQ(frame.width, 160);
  ASSERT_EQ(frame.height, 120);
  ASSERT_EQ(frame.rgb.size(), 160u * 120u * 3u);
  const std::uint16_t box_label = kLabelFirstObstacle;
  for (int u : { 67, 70, 79, 80, 92 })
  {
    EXPECT_EQ(frame.labels[frame.index(u, 60)], box_label) << u;
    EXPECT_NEAR(frame.depth[frame.index(u, 60)], 1.0, 1e-6) << u;
  }
  EXPECT_NE(frame.labels[frame.index(66, 60)], box_label);
  EXPECT_NE(frame.labels[frame.index(93, 60)], box_label);
  EXPECT_EQ(frame.labels[frame.index(80, 42)], box_label);
  EXPECT_EQ(frame.labels[frame.index(80, 41)], kLabelNone) << "above the box: nothing within 4 m";
  EXPECT_EQ(frame.depth[frame.index(80, 41)], std::numeric_limits<float>::infinity());
  // The face looks at the camera (-x), away from the light: ambient only, 0.45 of the material colour.
  const std::size_t c = 3 * frame.index(80, 60);
  EXPECT_EQ(frame.rgb[c], std::lround(255 * 0.45 * kStaticObstacleColour.r));
  EXPECT_EQ(frame.rgb[c + 1], std::lround(255 * 0.45 * kStaticObstacleColour.g));
  EXPECT_EQ(frame.rgb[c + 2], std::lround(255 * 0.45 * kStaticObstacleColour.b));
  // The post: its centre at bearing atan(1.2 / 2.95) to the left, u = 79.5 - 67.128 * 1.2 / 2.95 = 52.2.
  EXPECT_GT(countLabel(frame, kLabelFirstObstacle + 1), 0);
  EXPECT_EQ(frame.labels[frame.index(52, 60)], kLabelFirstObstacle + 1);
  // The bottom row looks down at the ground: depth = camera height / (row's slope), v = 119: b = 59.5 / fx.
  const double slope = 59.5 / cameraIntrinsics(cameraOn()).fy;
  EXPECT_EQ(frame.labels[frame.index(80, 119)], kLabelGround);
  EXPECT_NEAR(frame.depth[frame.index(80, 119)], kCameraZ / slope, 1e-6);
  EXPECT_EQ(frame.stamp, world->time());
}

// A low slab 0.3 to 0.7 m ahead of the camera, its top 1 cm below it: row 61 (b = 1.5 / fx = 0.0223, depth
// 0.01 / b = 0.45 m) sees the lit top (0.45 + 0.55 n.l, n = +z, l the light), rows 62-66 the front face, which
// looks away from the light (0.45): faces differ.
TEST(CameraFrame, ShadingMakesFacesDiffer)
{
  auto world = worldAtOrigin();
  world->setObstacles({ boxOfHeight(kCameraX + 0.5, 0.0, 0.4, 0.6, 0.02) });
  CameraFrame frame;
  world->renderCamera(cameraOn(), frame);
  const double lz = 0.88 / std::sqrt(0.4 * 0.4 + 0.25 * 0.25 + 0.88 * 0.88);
  const std::size_t top = frame.index(80, 61);
  ASSERT_EQ(frame.labels[top], kLabelFirstObstacle);
  EXPECT_NEAR(frame.depth[top], 0.01 / (1.5 / cameraIntrinsics(cameraOn()).fy), 1e-5);
  EXPECT_EQ(frame.rgb[3 * top], std::lround(255 * (0.45 + 0.55 * lz) * kStaticObstacleColour.r));
  for (int v = 62; v <= 66; ++v)
  {
    const std::size_t front = frame.index(80, v);
    ASSERT_EQ(frame.labels[front], kLabelFirstObstacle) << v;
    EXPECT_NEAR(frame.depth[front], 0.3, 1e-5) << v;
    EXPECT_EQ(frame.rgb[3 * front], std::lround(255 * 0.45 * kStaticObstacleColour.r)) << v;
  }
  EXPECT_EQ(frame.labels[frame.index(80, 67)], kLabelGround);
}

// The plant at (2.05, -0.5): 2 m ahead of the camera and 0.5 m to its right, at u = 79.5 + 67.128 * 0.5 / 2 =
// 96.3 (the optical frame agrees with the image: right of the head is the image's right half); green; the
// nearest of its surface at depth 2 - 0.06 m or a little more. Not seen by the range sensor.
TEST(CameraFrame, ThePlantIsSeenGreenAtItsBearingAndNotByTheRangeSensor)
{
  auto world = worldAtOrigin();
  const PlantConfig plant;
  world->setPlant(plant, 2.05, -0.5);
  CameraFrame frame;
  world->renderCamera(cameraOn(), frame);
  double sum = 0.0;
  int n = 0;
  for (int u = 0; u < frame.width; ++u)
    if (frame.labels[frame.index(u, 60)] == kLabelGoal)
    {
      sum += u;
      ++n;
      const std::size_t i = frame.index(u, 60);
      EXPECT_GT(frame.rgb[3 * i + 1], frame.rgb[3 * i]) << "green";
      EXPECT_GT(frame.rgb[3 * i + 1], frame.rgb[3 * i + 2]);
      EXPECT_GE(frame.depth[i], 2.0 - plant.radius - 1e-6);
      EXPECT_LE(frame.depth[i], 2.0 + plant.radius);
    }
  ASSERT_GT(n, 0);
  // Its width: 2 x 0.06 m at ~2 m is 3.9 px; its centre column within half a pixel of the hand value.
  EXPECT_GE(n, 3);
  EXPECT_LE(n, 5);
  EXPECT_NEAR(sum / n, 79.5 + 67.12797 * 0.5 / 2.0, 0.5);
  // Its top, 0.27 m above the camera at 1.94 m: about row 59.5 - 67.128 * 0.27 / 1.94 = 50.2.
  EXPECT_EQ(frame.labels[frame.index(96, 52)], kLabelGoal);
  EXPECT_NE(frame.labels[frame.index(96, 48)], kLabelGoal);

  // The range sensor sees no plant, even straight ahead and near.
  world->setPlant(plant, 0.6, 0.0);
  RangeSensorConfig sensor;
  for (double r : world->rangeScan(sensor))
    EXPECT_EQ(r, std::numeric_limits<double>::infinity());
  world->renderCamera(cameraOn(), frame);
  EXPECT_EQ(frame.labels[frame.index(80, 60)], kLabelGoal);
  EXPECT_NEAR(frame.depth[frame.index(80, 60)], 0.6 - kCameraX - plant.radius, 1e-3);
  world->clearPlant();
  world->renderCamera(cameraOn(), frame);
  EXPECT_EQ(countLabel(frame, kLabelGoal), 0);
}

// Bodies outside the field of view (100 deg: 50 deg either side) are not seen: one at 60 deg to the left, one
// behind; one 5 m ahead is beyond far (4 m).
TEST(CameraFrame, BodiesOutsideTheFieldOfViewOrRangeAreNotSeen)
{
  auto world = worldAtOrigin();
  const double a = 60.0 * M_PI / 180.0;
  world->setObstacles({ boxOfHeight(kCameraX + 2.0 * std::cos(a), 2.0 * std::sin(a), 0.1, 0.1, 0.1),
                        boxOfHeight(-2.0, 0.0, 0.3, 0.3, 0.5), boxOfHeight(5.1, 0.0, 0.2, 0.2, 0.3) });
  CameraFrame frame;
  world->renderCamera(cameraOn(), frame);
  EXPECT_EQ(countLabel(frame, kLabelFirstObstacle), 0);
  EXPECT_EQ(countLabel(frame, kLabelFirstObstacle + 1), 0);
  EXPECT_EQ(countLabel(frame, kLabelFirstObstacle + 2), 0);
  EXPECT_EQ(countLabel(frame, kLabelSnake), 0) << "the straight body is behind the camera";
  // The same box at 40 deg is in view.
  const double b = 40.0 * M_PI / 180.0;
  world->setObstacles({ boxOfHeight(kCameraX + 2.0 * std::cos(b), 2.0 * std::sin(b), 0.1, 0.1, 0.1) });
  world->renderCamera(cameraOn(), frame);
  EXPECT_GT(countLabel(frame, kLabelFirstObstacle), 0);
}

// The plant is not a body: a world with the plant on the snake's path steps exactly as one without it; and
// the same world renders the same frame twice.
TEST(CameraFrame, ThePlantDoesNotCollideAndRenderingOnlyReads)
{
  auto with = worldAtOrigin();
  auto without = worldAtOrigin();
  with->setPlant(PlantConfig(), 0.0, 0.0);  // on the head
  CameraFrame a, b;
  for (int n = 0; n < 60; ++n)
  {
    std::vector<double> q(with->jointAngles().size());
    for (std::size_t j = 0; j < q.size(); ++j)
      q[j] = 0.5 * std::sin(0.2 * n + 0.7 * j);
    with->setJointTargets(q);
    without->setJointTargets(q);
    with->step();
    without->step();
    if (n % 20 == 0)
      with->renderCamera(cameraOn(), a);
  }
  const std::vector<LinkPose> pa = with->linkPoses(), pb = without->linkPoses();
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(LinkPose)), 0);
  with->renderCamera(cameraOn(), a);
  with->renderCamera(cameraOn(), b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0);
}

// A moving obstacle is drawn where its path puts it now: a post crossing from left to right in front of the
// camera is in the image's left half at first and in its right half later.
TEST(CameraFrame, AMovingObstacleIsDrawnWhereItsPathPutsIt)
{
  auto world = worldAtOrigin();
  Obstacle post;
  post.shape = ObstacleShape::CYLINDER;
  post.radius = 0.05;
  post.x = 1.05;
  post.y = 0.6;
  post.motion = ObstacleMotion::SEGMENT;
  post.to_x = 1.05;
  post.to_y = -0.6;
  post.speed = 1.2;  // [m/s]: 1.2 m in 1 s
  world->setObstacles({ post });
  auto meanColumn = [&]() {
    CameraFrame frame;
    world->renderCamera(cameraOn(), frame);
    double sum = 0.0;
    int n = 0;
    for (int u = 0; u < frame.width; ++u)
      if (frame.labels[frame.index(u, 60)] == kLabelFirstObstacle)
      {
        sum += u;
        ++n;
      }
    return n ? sum / n : -1.0;
  };
  // y = 0.6 m at depth ~1 - 0.05 m: u = 79.5 - 67.128 * 0.6 / 0.95.. ~ 39
  EXPECT_NEAR(meanColumn(), 79.5 - 67.12797 * 0.6 / 1.0, 2.5);
  for (int n = 0; n < 120; ++n)
    world->step();
  const ObstaclePose now = world->obstaclePoses().front();
  EXPECT_NEAR(now.y, -0.6, 0.02);
  EXPECT_NEAR(meanColumn(), 79.5 - 67.12797 * now.y / 1.0, 2.5);
}

// The camera in the task. Off (the shipped camera.yaml, or any camera keys with enabled false): the task is
// today's bit for bit, on the paper's task and on an obstacle map, in the same process, and there is no frame.
// On: the same episode (rendering only reads the world), with a frame after the reset and after every action,
// stamped at the action's end, the plant at the goal.
TEST(CameraTask, OffIsTodaysTaskBitForBitAndOnOnlyAddsFrames)
{
  for (const std::string task_yaml : { "{}", "{obstacles: dead_end_line, observation: obstacles}" })
  {
    SCOPED_TRACE(task_yaml);
    const std::unique_ptr<SnakeTask> plain = makeTask(runWith("{task: " + task_yaml + "}"));
    const std::unique_ptr<SnakeTask> off =
        makeTask(runWith("{task: " + task_yaml + ", camera: {enabled: false, width: 64, far: 2.0}}"));
    const std::unique_ptr<SnakeTask> on =
        makeTask(runWith("{task: " + task_yaml + ", camera: {enabled: true, width: 64, height: 48}}"));
    EXPECT_EQ(plain->cameraFrame(), nullptr);
    EXPECT_EQ(off->cameraFrame(), nullptr);
    ASSERT_NE(on->camera(), nullptr);
    std::vector<Observation> obs[3];
    std::vector<double> rewards[3];
    std::vector<int> flags[3];
    std::vector<double> heads[3];
    SnakeTask* tasks[3] = { plain.get(), off.get(), on.get() };
    for (int k = 0; k < 3; ++k)
    {
      obs[k].push_back(tasks[k]->reset(11));
      for (int step = 0; step < 10; ++step)
      {
        const StepResult r = tasks[k]->step(step % 3);
        obs[k].push_back(r.next_observation);
        rewards[k].push_back(r.reward);
        flags[k].push_back(r.terminated * 4 + r.failed * 2 + r.collided);
        const HeadPose h = tasks[k]->headPose();
        heads[k].insert(heads[k].end(), { h.x, h.y, h.yaw });
        if (k == 2)
        {
          const CameraFrame* frame = on->cameraFrame();
          ASSERT_NE(frame, nullptr);
          EXPECT_EQ(frame->width, 64);
          EXPECT_EQ(frame->height, 48);
          EXPECT_EQ(frame->stamp, on->simTime());
        }
        if (r.terminated || r.failed)
          break;
      }
    }
    for (int k : { 1, 2 })
    {
      EXPECT_EQ(obs[0], obs[k]) << k;
      ASSERT_EQ(rewards[0].size(), rewards[k].size());
      EXPECT_EQ(std::memcmp(rewards[0].data(), rewards[k].data(), rewards[0].size() * sizeof(double)), 0) << k;
      EXPECT_EQ(flags[0], flags[k]);
      ASSERT_EQ(heads[0].size(), heads[k].size());
      EXPECT_EQ(std::memcmp(heads[0].data(), heads[k].data(), heads[0].size() * sizeof(double)), 0) << k;
    }
  }
}

// With the camera on, the plant stands at the episode's goal: turning the head towards it shows it.
TEST(CameraTask, ThePlantStandsAtTheGoal)
{
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{camera: {enabled: true}}"));
  bool seen = false;
  for (std::uint64_t seed = 1; seed <= 20 && !seen; ++seed)
  {
    task->reset(seed);
    const GoalSighting goal = task->goalSighting();
    const int goal_pixels = countLabel(*task->cameraFrame(), kLabelGoal);
    // In view (|beta| < 45 deg, within 3.5 m) the plant is seen; behind the head (|beta| > 60 deg) it is not.
    if (std::abs(goal.beta_deg) < 45.0 && goal.distance < 3.5)
    {
      EXPECT_GT(goal_pixels, 0) << seed;
      seen = true;
    }
    else if (std::abs(goal.beta_deg) > 60.0)
    {
      EXPECT_EQ(goal_pixels, 0) << seed;
    }
  }
  EXPECT_TRUE(seen) << "no seed put the goal in view";
}

}  // namespace
}  // namespace snake_ddqn
