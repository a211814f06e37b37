// Any camera's messages as the detector's frame and camera, and the detection as a message: the CameraInfo's K
// (not the symmetric model) in the bearing, bgr8 swapped, 16UC1 millimetres in metres and 0 as no reading,
// row padding and byte order, and every message it cannot read an error rather than a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/ros/perception_messages.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

/// A camera info of `width` x `height` px with fx, fy, cx, cy [px].
sensor_msgs::CameraInfo info(std::uint32_t width, std::uint32_t height, double fx, double fy, double cx, double cy)
{
  sensor_msgs::CameraInfo m;
  m.header.frame_id = "camera_optical_frame";
  m.width = width;
  m.height = height;
  m.distortion_model = "plumb_bob";
  m.D.assign(5, 0.0);
  m.K = { fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0 };
  return m;
}

sensor_msgs::Image image(const std::string& encoding, std::uint32_t width, std::uint32_t height,
                         std::uint32_t bytes_per_pixel, std::uint32_t padding = 0)
{
  sensor_msgs::Image m;
  m.header.frame_id = "camera_optical_frame";
  m.header.stamp = ros::Time(7, 250000000);
  m.encoding = encoding;
  m.width = width;
  m.height = height;
  m.step = width * bytes_per_pixel + padding;
  m.data.assign(static_cast<std::size_t>(m.step) * height, 0);
  return m;
}

void setFloat(sensor_msgs::Image& depth, std::size_t column, std::size_t row, float value)
{
  std::memcpy(&depth.data[row * depth.step + 4 * column], &value, sizeof(float));  // little-endian host
}

/// 8 x 8 px (the smallest camera.yaml allows), fx = fy = 4, the principal point at the centre.
CameraConfig smallCamera()
{
  return cameraConfigFromInfo(info(8, 8, 4.0, 4.0, 3.5, 3.5), CameraConfig());
}

TEST(PerceptionMessages, CameraInfoKIsWhatTheBearingUses)
{
  // 400 x 240 px, fx 200, fy 210 and the principal point 9.5 px left of the centre, as a calibrated device has.
  const CameraConfig camera = cameraConfigFromInfo(info(400, 240, 200.0, 210.0, 190.0, 110.0), CameraConfig());
  EXPECT_EQ(camera.width, 400);
  EXPECT_EQ(camera.height, 240);
  ASSERT_TRUE(camera.intrinsics.has_value());
  const CameraIntrinsics k = cameraIntrinsics(camera);
  EXPECT_EQ(k.fx, 200.0);
  EXPECT_EQ(k.fy, 210.0);
  EXPECT_EQ(k.cx, 190.0);
  EXPECT_EQ(k.cy, 110.0);
  EXPECT_NEAR(camera.horizontal_fov, 90.0, 1e-12);  // 2 atan(200 / 200)
  // No pitch: bearing = -atan((u - cx) / fx), whatever the row.
  EXPECT_NEAR(pixelBearing(camera, 190.0, 17.0), 0.0, 1e-15);  // the principal point, not the centre 199.5
  EXPECT_NEAR(pixelBearing(camera, 390.0, 110.0), -kPi / 4.0, 1e-15);
  EXPECT_NEAR(pixelBearing(camera, 90.0, 110.0), std::atan(0.5), 1e-15);
  // Pitched 30 deg down: the ray through (cx + fx, cy) is (1, 0, 1) optical = (cos 30, -1, -sin 30) in the head.
  CameraConfig pitched_mount;
  pitched_mount.mount.pitch = 30.0;
  const CameraConfig pitched = cameraConfigFromInfo(info(400, 240, 200.0, 210.0, 190.0, 110.0), pitched_mount);
  EXPECT_EQ(pitched.mount.pitch, 30.0);
  EXPECT_NEAR(pixelBearing(pitched, 390.0, 110.0), -std::atan2(1.0, std::cos(kPi / 6.0)), 1e-12);
  // Depth 2 m along the optical axis at the principal point: 2 cos 30 deg horizontally.
  EXPECT_NEAR(pixelHorizontalDistance(pitched, 190.0, 110.0, 2.0), 2.0 * std::cos(kPi / 6.0), 1e-12);
}

TEST(PerceptionMessages, TheSimulatorsCameraInfoGivesItsOwnModelBack)
{
  // The info the simulator publishes (cameraInfoMessage's K of the default camera) gives the same intrinsics.
  const CameraConfig sim;
  const CameraIntrinsics k = cameraIntrinsics(sim);
  const CameraConfig read = cameraConfigFromInfo(info(160, 120, k.fx, k.fy, k.cx, k.cy), sim);
  EXPECT_NEAR(read.horizontal_fov, 100.0, 1e-12);
  for (double u : { 0.0, 40.0, 79.5, 131.0, 159.0 })
    EXPECT_EQ(pixelBearing(read, u, 30.0), pixelBearing(sim, u, 30.0)) << u;
}

TEST(PerceptionMessages, CameraInfoThatIsNoPinholeModelIsAnError)
{
  const CameraConfig base;
  EXPECT_THROW(cameraConfigFromInfo(info(0, 0, 4.0, 4.0, 0.0, 0.0), base), CameraMessageError);
  try
  {
    cameraConfigFromInfo(info(160, 120, 0.0, 0.0, 0.0, 0.0), base);  // an uncalibrated camera
    FAIL() << "no error";
  }
  catch (const CameraMessageError& e)
  {
    EXPECT_NE(std::string(e.what()).find("fx 0.0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cameraConfigFromInfo(info(160, 120, 1.0, 1.0, 79.5, 59.5), base), CameraMessageError);  // 178 deg
  sensor_msgs::CameraInfo binned = info(160, 120, 100.0, 100.0, 79.5, 59.5);
  binned.binning_x = 2;
  EXPECT_THROW(cameraConfigFromInfo(binned, base), CameraMessageError);
}

TEST(PerceptionMessages, TheIntrinsicsOverrideIsValidatedAndOnlyWhenSet)
{
  CameraConfig camera;
  EXPECT_NO_THROW(camera.validate());
  camera.intrinsics = CameraIntrinsics{ 100.0, 100.0, 79.5, 59.5 };
  EXPECT_NO_THROW(camera.validate());
  camera.intrinsics->fy = 0.0;
  try
  {
    camera.validate();
    FAIL() << "no error";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(std::string(e.what()),
              "camera: key 'intrinsics.fy': value '0.0' is invalid: expected a finite number above 0 [px]");
  }
  camera.intrinsics = CameraIntrinsics{ 100.0, 100.0, std::numeric_limits<double>::quiet_NaN(), 59.5 };
  EXPECT_THROW(camera.validate(), ConfigError);
}

TEST(PerceptionMessages, Rgb8AndBgr8WithRowPadding)
{
  const CameraConfig camera = smallCamera();
  sensor_msgs::Image depth = image("32FC1", 8, 8, 4);
  for (const char* encoding : { "rgb8", "bgr8" })
  {
    sensor_msgs::Image colour = image(encoding, 8, 8, 3, /*padding=*/5);
    colour.data[0] = 1, colour.data[1] = 2, colour.data[2] = 3;  // (0, 0)
    const std::size_t second_row = colour.step;                  // (0, 1), after the padding
    colour.data[second_row] = 4, colour.data[second_row + 1] = 5, colour.data[second_row + 2] = 6;
    const CameraFrame frame = cameraFrameFromImages(colour, depth, camera);
    ASSERT_EQ(frame.rgb.size(), 3u * 64u);
    const bool bgr = std::string(encoding) == "bgr8";
    EXPECT_EQ(frame.rgb[0], bgr ? 3 : 1) << encoding;
    EXPECT_EQ(frame.rgb[1], 2) << encoding;
    EXPECT_EQ(frame.rgb[2], bgr ? 1 : 3) << encoding;
    const std::size_t i = 3 * frame.index(0, 1);
    EXPECT_EQ(frame.rgb[i], bgr ? 6 : 4) << encoding;
    EXPECT_EQ(frame.rgb[i + 2], bgr ? 4 : 6) << encoding;
    EXPECT_DOUBLE_EQ(frame.stamp, 7.25);
    EXPECT_EQ(frame.width, 8);
    EXPECT_EQ(frame.height, 8);
  }
}

TEST(PerceptionMessages, DepthIn32FC1Metres)
{
  const CameraConfig camera = smallCamera();
  const sensor_msgs::Image colour = image("rgb8", 8, 8, 3);
  sensor_msgs::Image depth = image("32FC1", 8, 8, 4);
  setFloat(depth, 0, 0, 1.25f);
  setFloat(depth, 1, 0, std::numeric_limits<float>::infinity());   // REP 118: too far
  setFloat(depth, 2, 0, -std::numeric_limits<float>::infinity());  // too near
  setFloat(depth, 3, 0, std::numeric_limits<float>::quiet_NaN());  // no reading
  const CameraFrame frame = cameraFrameFromImages(colour, depth, camera);
  EXPECT_EQ(frame.depth[0], 1.25f);
  EXPECT_EQ(frame.depth[1], std::numeric_limits<float>::infinity());
  EXPECT_EQ(frame.depth[2], -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(frame.depth[3]));
  EXPECT_EQ(frame.depth[4], 0.0f);
}

TEST(PerceptionMessages, DepthIn16UC1MillimetresAndZeroAsNoReading)
{
  const CameraConfig camera = smallCamera();
  const sensor_msgs::Image colour = image("bgr8", 8, 8, 3);
  sensor_msgs::Image depth = image("16UC1", 8, 8, 2);
  depth.data[0] = 0xDC, depth.data[1] = 0x05;  // 1500 mm, little-endian
  depth.data[2] = 0x01, depth.data[3] = 0x00;  // 1 mm
  // (2, 0) stays 0: no reading
  depth.data[6] = 0xFF, depth.data[7] = 0xFF;  // 65535 mm, the largest
  const CameraFrame frame = cameraFrameFromImages(colour, depth, camera);
  EXPECT_FLOAT_EQ(frame.depth[0], 1.5f);
  EXPECT_FLOAT_EQ(frame.depth[1], 0.001f);
  EXPECT_TRUE(std::isnan(frame.depth[2]));
  EXPECT_FLOAT_EQ(frame.depth[3], 65.535f);

  depth.is_bigendian = 1;
  depth.data[0] = 0x05, depth.data[1] = 0xDC;  // 1500 mm, big-endian
  EXPECT_FLOAT_EQ(cameraFrameFromImages(colour, depth, camera).depth[0], 1.5f);
}

/// The error's text for converting colour and depth, or "" if none.
std::string conversionError(const sensor_msgs::Image& colour, const sensor_msgs::Image& depth,
                            const CameraConfig& camera)
{
  try
  {
    cameraFrameFromImages(colour, depth, camera);
  }
  catch (const CameraMessageError& e)
  {
    return e.what();
  }
  return "";
}

TEST(PerceptionMessages, WhatCannotBeReadIsAnErrorNamingIt)
{
  const CameraConfig camera = smallCamera();
  const sensor_msgs::Image colour = image("rgb8", 8, 8, 3), depth = image("32FC1", 8, 8, 4);
  ASSERT_EQ(conversionError(colour, depth, camera), "");
  EXPECT_EQ(conversionError(image("mono8", 8, 8, 1), depth, camera),
            "colour image: encoding 'mono8': expected rgb8 or bgr8");
  EXPECT_EQ(conversionError(colour, image("32FC3", 8, 8, 12), camera),
            "depth image: encoding '32FC3': expected 32FC1 [m] or 16UC1 [mm]");
  EXPECT_EQ(conversionError(image("rgb8", 16, 8, 3), depth, camera),
            "colour image: size 16 x 8 px: expected the camera info's 8 x 8 px");
  EXPECT_EQ(conversionError(colour, image("16UC1", 8, 6, 2), camera),
            "depth image: size 8 x 6 px: expected the camera info's 8 x 8 px");
  sensor_msgs::Image short_data = colour;
  short_data.data.resize(100);
  EXPECT_EQ(conversionError(short_data, depth, camera),
            "colour image: data of 100 bytes: expected at least 192 for its size and step");
  sensor_msgs::Image short_step = depth;
  short_step.step = 16;
  EXPECT_EQ(conversionError(colour, short_step, camera), "depth image: step 16: expected at least 32 bytes (32FC1)");
  sensor_msgs::Image other_frame = depth;
  other_frame.header.frame_id = "depth_optical_frame";
  EXPECT_EQ(conversionError(colour, other_frame, camera),
            "depth image: frame_id 'depth_optical_frame': expected the colour image's 'camera_optical_frame' (a "
            "depth image registered to the colour camera)");
}

TEST(PerceptionMessages, DetectionMessage)
{
  std_msgs::Header header;
  header.stamp = ros::Time(3, 5);
  header.frame_id = "camera_optical_frame";
  GoalDetection seen;
  seen.visible = true;
  seen.bearing = 0.25;
  seen.range = 1.5;
  seen.box = PixelBox{ 2, 5, 3, 4 };
  seen.confidence = 0.75;
  const snake_ddqn::GoalDetectionStamped m = goalDetectionMessage(seen, header);
  EXPECT_EQ(m.header.stamp, ros::Time(3, 5));
  EXPECT_EQ(m.header.frame_id, "camera_optical_frame");
  EXPECT_TRUE(m.visible);
  EXPECT_EQ(m.bearing, 0.25);
  EXPECT_EQ(m.range, 1.5);
  EXPECT_EQ(m.confidence, 0.75);
  EXPECT_EQ(m.box.x_offset, 2u);
  EXPECT_EQ(m.box.y_offset, 3u);
  EXPECT_EQ(m.box.width, 4u);   // columns 2..5
  EXPECT_EQ(m.box.height, 2u);  // rows 3..4

  const snake_ddqn::GoalDetectionStamped none = goalDetectionMessage(GoalDetection(), header);
  EXPECT_FALSE(none.visible);
  EXPECT_TRUE(std::isnan(none.bearing));
  EXPECT_TRUE(std::isnan(none.range));
  EXPECT_EQ(none.confidence, 0.0);
  EXPECT_EQ(none.box.width, 0u);
}

TEST(PerceptionMessages, TheColourDetectorOnConvertedMessages)
{
  // 8 x 8 px, fx = fy = 4, the principal point (2.5, 3.5) one pixel left of the centre. A 2 x 2 px green blob
  // at columns 5-6, rows 3-4: its centroid u = 5.5 is 3 px right of cx, so bearing = -atan(3 / 4); its depth
  // 1.5 m (16UC1) on the optical axis' row band gives a horizontal distance of 1.5 hypot(1, (u - cx) / fx) at
  // each pixel: columns 5 and 6 are 2.5 and 3.5 px right, their median (the mean of the two middle values of
  // four, two of each) 1.5 (hypot(1, 2.5 / 4) + hypot(1, 3.5 / 4)) / 2 [m], plus the plant's radius 0.06 m.
  const CameraConfig camera = cameraConfigFromInfo(info(8, 8, 4.0, 4.0, 2.5, 3.5), CameraConfig());
  sensor_msgs::Image colour = image("bgr8", 8, 8, 3), depth = image("16UC1", 8, 8, 2);
  for (std::size_t row : { 3u, 4u })
    for (std::size_t column : { 5u, 6u })
    {
      std::uint8_t* pixel = &colour.data[row * colour.step + 3 * column];
      pixel[0] = 40, pixel[1] = 200, pixel[2] = 20;  // b, g, r: the plant's green
      depth.data[row * depth.step + 2 * column] = 0xDC;
      depth.data[row * depth.step + 2 * column + 1] = 0x05;  // 1500 mm
    }
  const GoalDetection d = ColourGoalDetector().detect(cameraFrameFromImages(colour, depth, camera), camera);
  ASSERT_TRUE(d.visible);
  // v = 3.5 = cy: the rows lie on the optical axis' plane, so the bearing is the column's alone.
  EXPECT_NEAR(d.bearing, -std::atan(3.0 / 4.0), 1e-12);
  const double mid_rows = 1.5 * (std::hypot(1.0, 2.5 / 4.0) + std::hypot(1.0, 3.5 / 4.0)) / 2.0;
  EXPECT_NEAR(d.range, mid_rows + 0.06, 1e-6);
  EXPECT_EQ(d.box.column_min, 5);
  EXPECT_EQ(d.box.column_max, 6);
  EXPECT_EQ(d.box.row_min, 3);
  EXPECT_EQ(d.box.row_max, 4);
}

}  // namespace
}  // namespace snake_ddqn
