#include "snake_ddqn/ros/perception_messages.h"

#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{

[[noreturn]] void fail(const std::string& what)
{
  throw CameraMessageError(what);
}

std::string sizeText(std::uint32_t width, std::uint32_t height)
{
  return std::to_string(width) + " x " + std::to_string(height) + " px";
}

/// Throws unless `image` is `camera`'s size and its step and data hold `bytes_per_pixel` a pixel.
void checkLayout(const sensor_msgs::Image& image, const CameraConfig& camera, std::size_t bytes_per_pixel,
                 const std::string& what)
{
  if (image.width != static_cast<std::uint32_t>(camera.width) ||
      image.height != static_cast<std::uint32_t>(camera.height))
    fail(what + ": size " + sizeText(image.width, image.height) + ": expected the camera info's " +
         sizeText(static_cast<std::uint32_t>(camera.width), static_cast<std::uint32_t>(camera.height)));
  const std::size_t row = bytes_per_pixel * image.width;
  if (image.step < row)
    fail(what + ": step " + std::to_string(image.step) + ": expected at least " + std::to_string(row) +
         " bytes (" + image.encoding + ")");
  const std::size_t needed = static_cast<std::size_t>(image.step) * (image.height - 1) + row;
  if (image.data.size() < needed)
    fail(what + ": data of " + std::to_string(image.data.size()) + " bytes: expected at least " +
         std::to_string(needed) + " for its size and step");
}

/// The bytes of one multi-byte sample in the image's byte order as a host integer.
std::uint32_t sample(const std::uint8_t* bytes, std::size_t count, bool big_endian)
{
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < count; ++i)
    value |= static_cast<std::uint32_t>(bytes[big_endian ? i : count - 1 - i]) << (8 * (count - 1 - i));
  return value;
}
}  // namespace

CameraConfig cameraConfigFromInfo(const sensor_msgs::CameraInfo& info, const CameraConfig& mount_and_plant)
{
  if (info.width == 0 || info.height == 0)
    fail("camera_info: size " + sizeText(info.width, info.height) + ": expected a calibrated camera's image size");
  if (info.binning_x > 1 || info.binning_y > 1)
    fail("camera_info: binning " + std::to_string(info.binning_x) + " x " + std::to_string(info.binning_y) +
         ": expected none (0 or 1): binned images are not supported");
  const sensor_msgs::RegionOfInterest& roi = info.roi;
  if (roi.width != 0 && (roi.x_offset != 0 || roi.y_offset != 0 || roi.width != info.width ||
                         roi.height != info.height))
    fail("camera_info: roi of " + sizeText(roi.width, roi.height) + " at (" + std::to_string(roi.x_offset) + ", " +
         std::to_string(roi.y_offset) + "): expected the full image: cropped images are not supported");
  const double fx = info.K[0], fy = info.K[4], cx = info.K[2], cy = info.K[5];
  if (!(fx > 0.0 && fy > 0.0) || !std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(cx) ||
      !std::isfinite(cy))
    fail("camera_info: K's fx " + doubleToYamlText(fx) + ", fy " + doubleToYamlText(fy) + ", cx " +
         doubleToYamlText(cx) + ", cy " + doubleToYamlText(cy) +
         ": expected finite focal lengths above 0 [px] (an uncalibrated camera sends K = 0)");

  CameraConfig camera = mount_and_plant;
  camera.width = static_cast<int>(info.width);
  camera.height = static_cast<int>(info.height);
  camera.horizontal_fov = 2.0 * std::atan(info.width / 2.0 / fx) * 180.0 / M_PI;
  camera.intrinsics = CameraIntrinsics{ fx, fy, cx, cy };
  try
  {
    camera.validate();
  }
  catch (const ConfigError& e)
  {
    fail(std::string("camera_info: ") + e.what());
  }
  return camera;
}

CameraFrame cameraFrameFromImages(const sensor_msgs::Image& colour, const sensor_msgs::Image& depth,
                                  const CameraConfig& camera)
{
  namespace enc = sensor_msgs::image_encodings;
  const bool bgr = colour.encoding == enc::BGR8;
  if (colour.encoding != enc::RGB8 && !bgr)
    fail("colour image: encoding '" + colour.encoding + "': expected rgb8 or bgr8");
  const bool millimetres = depth.encoding == enc::TYPE_16UC1;
  if (depth.encoding != enc::TYPE_32FC1 && !millimetres)
    fail("depth image: encoding '" + depth.encoding + "': expected 32FC1 [m] or 16UC1 [mm]");
  if (!colour.header.frame_id.empty() && !depth.header.frame_id.empty() &&
      colour.header.frame_id != depth.header.frame_id)
    fail("depth image: frame_id '" + depth.header.frame_id + "': expected the colour image's '" +
         colour.header.frame_id + "' (a depth image registered to the colour camera)");
  checkLayout(colour, camera, 3, "colour image");
  const std::size_t depth_bytes = millimetres ? 2 : 4;
  checkLayout(depth, camera, depth_bytes, "depth image");

  CameraFrame frame;
  frame.width = camera.width;
  frame.height = camera.height;
  frame.stamp = colour.header.stamp.toSec();
  const std::size_t w = colour.width, h = colour.height;
  frame.rgb.resize(3 * w * h);
  frame.depth.resize(w * h);
  for (std::size_t row = 0; row < h; ++row)
  {
    const std::uint8_t* in = colour.data.data() + row * colour.step;
    std::uint8_t* out = frame.rgb.data() + 3 * w * row;
    for (std::size_t column = 0; column < w; ++column, in += 3, out += 3)
    {
      out[0] = bgr ? in[2] : in[0];
      out[1] = in[1];
      out[2] = bgr ? in[0] : in[2];
    }
    const std::uint8_t* d = depth.data.data() + row * depth.step;
    float* metres = frame.depth.data() + w * row;
    for (std::size_t column = 0; column < w; ++column, d += depth_bytes)
    {
      const std::uint32_t bits = sample(d, depth_bytes, depth.is_bigendian != 0);
      if (millimetres)  // REP 118: 0 is no reading (too near, too far or invalid alike): unknown
        metres[column] = bits == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(bits) * 0.001f;
      else
        std::memcpy(&metres[column], &bits, sizeof(float));
    }
  }
  return frame;
}

snake_ddqn::GoalDetectionStamped goalDetectionMessage(const GoalDetection& detection,
                                                  const std_msgs::Header& header)
{
  snake_ddqn::GoalDetectionStamped message;
  message.header = header;
  message.visible = detection.visible;
  if (!detection.visible)
  {
    message.bearing = message.range = std::numeric_limits<double>::quiet_NaN();
    message.confidence = 0.0;
    return message;
  }
  message.bearing = detection.bearing;
  message.range = detection.range;
  message.confidence = detection.confidence;
  const PixelBox& box = detection.box;
  message.box.x_offset = static_cast<std::uint32_t>(box.column_min);
  message.box.y_offset = static_cast<std::uint32_t>(box.row_min);
  message.box.width = static_cast<std::uint32_t>(box.column_max - box.column_min + 1);
  message.box.height = static_cast<std::uint32_t>(box.row_max - box.row_min + 1);
  return message;
}

}  // namespace snake_ddqn
