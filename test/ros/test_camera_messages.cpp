// The camera's frames as ROS messages: rgb8 and 32FC1 images with their sizes, steps, frame and bytes, and the
// CameraInfo of the pinhole model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "snake_ddqn/ros/camera_messages.h"

namespace snake_ddqn
{
namespace
{
CameraFrame handMadeFrame()
{
  CameraFrame frame;
  frame.width = 3;
  frame.height = 2;
  for (int i = 0; i < 6; ++i)
  {
    frame.rgb.insert(frame.rgb.end(), { static_cast<std::uint8_t>(10 * i), static_cast<std::uint8_t>(10 * i + 1),
                                        static_cast<std::uint8_t>(10 * i + 2) });
    frame.depth.push_back(0.5f * static_cast<float>(i));
    frame.labels.push_back(kLabelGround);
  }
  frame.depth[5] = std::numeric_limits<float>::infinity();
  return frame;
}

TEST(CameraMessages, ColourImageIsRgb8RowMajor)
{
  const CameraFrame frame = handMadeFrame();
  const sensor_msgs::Image image = colourImageMessage(frame, "camera_optical_frame", ros::Time(12.5));
  EXPECT_EQ(image.encoding, "rgb8");
  EXPECT_EQ(image.width, 3u);
  EXPECT_EQ(image.height, 2u);
  EXPECT_EQ(image.step, 9u);
  EXPECT_EQ(image.is_bigendian, 0);
  EXPECT_EQ(image.header.frame_id, "camera_optical_frame");
  EXPECT_EQ(image.header.stamp, ros::Time(12.5));
  ASSERT_EQ(image.data.size(), 18u);
  // Pixel (column 1, row 1) = index 4: bytes 40, 41, 42 at 1 * step + 1 * 3.
  EXPECT_EQ(image.data[9 + 3], 40);
  EXPECT_EQ(image.data[9 + 5], 42);
}

TEST(CameraMessages, DepthImageIs32FC1Metres)
{
  const CameraFrame frame = handMadeFrame();
  const sensor_msgs::Image image = depthImageMessage(frame, "f", ros::Time(1.0));
  EXPECT_EQ(image.encoding, "32FC1");
  EXPECT_EQ(image.step, 12u);
  ASSERT_EQ(image.data.size(), 24u);
  float value = 0.0f;
  std::memcpy(&value, &image.data[4 * 4], sizeof(float));
  EXPECT_EQ(value, 2.0f);
  std::memcpy(&value, &image.data[5 * 4], sizeof(float));
  EXPECT_EQ(value, std::numeric_limits<float>::infinity());
}

TEST(CameraMessages, CameraInfoIsThePinholeModel)
{
  CameraConfig camera;
  camera.width = 160;
  camera.height = 120;
  camera.horizontal_fov = 90.0;  // fx = 80 / tan(45 deg) = 80 px
  const sensor_msgs::CameraInfo info = cameraInfoMessage(camera, "f", ros::Time(2.0));
  EXPECT_EQ(info.width, 160u);
  EXPECT_EQ(info.height, 120u);
  EXPECT_EQ(info.header.frame_id, "f");
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  ASSERT_EQ(info.D.size(), 5u);
  EXPECT_NEAR(info.K[0], 80.0, 1e-9);
  EXPECT_NEAR(info.K[4], 80.0, 1e-9);
  EXPECT_EQ(info.K[2], 79.5);
  EXPECT_EQ(info.K[5], 59.5);
  EXPECT_EQ(info.K[8], 1.0);
  EXPECT_NEAR(info.P[0], 80.0, 1e-9);
  EXPECT_EQ(info.P[2], 79.5);
  EXPECT_EQ(info.P[3], 0.0);
  EXPECT_EQ(info.P[10], 1.0);
}

}  // namespace
}  // namespace snake_ddqn
