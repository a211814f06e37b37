#include "snake_ddqn/rl/perception/goal_detector.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
namespace
{
/// The direction of pixel (u, v)'s ray in the head frame (x forward, y left, z up), one unit of depth along it.
std::array<double, 3> headRay(const CameraConfig& camera, double u, double v)
{
  const CameraIntrinsics k = cameraIntrinsics(camera);
  const std::array<double, 3> optical{ (u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0 };
  const OpticalPose pose = opticalPose(camera.mount);
  std::array<double, 3> head{};
  for (std::size_t i = 0; i < 3; ++i)
    head[i] = pose.rotation[i][0] * optical[0] + pose.rotation[i][1] * optical[1] + pose.rotation[i][2] * optical[2];
  return head;
}
}  // namespace

double pixelBearing(const CameraConfig& camera, double u, double v)
{
  const std::array<double, 3> d = headRay(camera, u, v);
  return std::atan2(d[1], d[0]);
}

double pixelHorizontalDistance(const CameraConfig& camera, double u, double v, double depth)
{
  const std::array<double, 3> d = headRay(camera, u, v);
  return depth * std::hypot(d[0], d[1]);
}

void checkFrameMatches(const CameraFrame& frame, const CameraConfig& camera)
{
  const std::size_t n = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  if (frame.width != camera.width || frame.height != camera.height || frame.rgb.size() != 3 * n ||
      frame.depth.size() != n)
    throw std::invalid_argument("goal detector: a frame of " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) + " px (" + std::to_string(frame.rgb.size()) +
                                " rgb bytes, " + std::to_string(frame.depth.size()) + " depths) for a camera of " +
                                std::to_string(camera.width) + " x " + std::to_string(camera.height) + " px");
}

}  // namespace snake_ddqn
