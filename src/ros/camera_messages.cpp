#include "snake_ddqn/ros/camera_messages.h"

#include <sensor_msgs/image_encodings.h>

#include <cstring>

namespace snake_ddqn
{
namespace
{
sensor_msgs::Image header(const CameraFrame& frame, const std::string& optical_frame, const ros::Time& stamp)
{
  sensor_msgs::Image image;
  image.header.frame_id = optical_frame;
  image.header.stamp = stamp;
  image.width = static_cast<std::uint32_t>(frame.width);
  image.height = static_cast<std::uint32_t>(frame.height);
  image.is_bigendian = 0;
  return image;
}
}  // namespace

sensor_msgs::Image colourImageMessage(const CameraFrame& frame, const std::string& optical_frame,
                                      const ros::Time& stamp)
{
  sensor_msgs::Image image = header(frame, optical_frame, stamp);
  image.encoding = sensor_msgs::image_encodings::RGB8;
  image.step = 3 * image.width;
  image.data = frame.rgb;
  return image;
}

sensor_msgs::Image depthImageMessage(const CameraFrame& frame, const std::string& optical_frame,
                                     const ros::Time& stamp)
{
  sensor_msgs::Image image = header(frame, optical_frame, stamp);
  image.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  image.step = static_cast<std::uint32_t>(sizeof(float)) * image.width;
  image.data.resize(frame.depth.size() * sizeof(float));
  if (!frame.depth.empty())
    std::memcpy(image.data.data(), frame.depth.data(), image.data.size());  // little-endian floats
  return image;
}

sensor_msgs::CameraInfo cameraInfoMessage(const CameraConfig& camera, const std::string& optical_frame,
                                          const ros::Time& stamp)
{
  const CameraIntrinsics k = cameraIntrinsics(camera);
  sensor_msgs::CameraInfo info;
  info.header.frame_id = optical_frame;
  info.header.stamp = stamp;
  info.width = static_cast<std::uint32_t>(camera.width);
  info.height = static_cast<std::uint32_t>(camera.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = { k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0 };
  info.R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  info.P = { k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0 };
  return info;
}

}  // namespace snake_ddqn
