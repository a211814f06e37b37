// Any camera's messages as what a goal detector reads, and its detection as a message: sensor_msgs/Image (colour
// and depth) + CameraInfo -> CameraFrame and CameraConfig, GoalDetection -> snake_ddqn/GoalDetectionStamped.
#ifndef SNAKE_DDQN_ROS_PERCEPTION_MESSAGES_H
#define SNAKE_DDQN_ROS_PERCEPTION_MESSAGES_H

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Header.h>

#include <stdexcept>
#include <string>

#include "snake_ddqn/GoalDetectionStamped.h"
#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/sim/camera.h"

namespace snake_ddqn
{
/// A message a detector cannot read (its encoding, its size, a camera info without a pinhole model); what()
/// names the field, its value and what was expected.
class CameraMessageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The camera that took the images `info` describes, as a detector reads it: `mount_and_plant`'s mount and plant
/// (a CameraInfo carries neither: they are the node's parameters), the message's width and height, and its
/// K as the intrinsics (CameraConfig::intrinsics: fx = K[0], fy = K[4], cx = K[2], cy = K[5] [px]), so that
/// pixelBearing uses the device's principal point and focal lengths. horizontal_fov is set to what fx gives
/// (2 atan(width / 2 / fx)), for the log. Distortion is not undone: feed rectified images (image_proc) if D
/// is not zero. Throws CameraMessageError for a size or K a pinhole model cannot have (0 x 0, fx <= 0, a
/// field of view of 170 deg or more).
CameraConfig cameraConfigFromInfo(const sensor_msgs::CameraInfo& info, const CameraConfig& mount_and_plant);

/// The colour image (rgb8, or bgr8 swapped to rgb8) and the depth image registered to it (32FC1 [m] as is,
/// REP 118; or 16UC1 [mm], 0 = no reading -> NaN) as one frame for `camera`, stamped with the colour image's
/// stamp [s]. Honours each message's step (row padding) and is_bigendian. Throws CameraMessageError for another
/// encoding (naming it and the accepted ones), a size other than camera's, a step or data too short for the
/// size, or a depth image in another frame than the colour image (it would not be registered to it).
CameraFrame cameraFrameFromImages(const sensor_msgs::Image& colour, const sensor_msgs::Image& depth,
                                  const CameraConfig& camera);

/// `detection` as a message with `header` (the colour image's). Not visible: bearing and range NaN, box all 0,
/// confidence 0. The box [px]: x_offset = column_min, y_offset = row_min, width and height inclusive of both ends.
snake_ddqn::GoalDetectionStamped goalDetectionMessage(const GoalDetection& detection,
                                                  const std_msgs::Header& header);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_PERCEPTION_MESSAGES_H
