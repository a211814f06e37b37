// The camera's frames as ROS messages: sensor_msgs/Image (rgb8, depth 32FC1) and CameraInfo.
#ifndef SNAKE_DDQN_ROS_CAMERA_MESSAGES_H
#define SNAKE_DDQN_ROS_CAMERA_MESSAGES_H

#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <string>

#include "snake_ddqn/sim/camera.h"

namespace snake_ddqn
{
/// The colour image of `frame`: rgb8, row-major from the top-left pixel, in `optical_frame`.
sensor_msgs::Image colourImageMessage(const CameraFrame& frame, const std::string& optical_frame,
                                      const ros::Time& stamp);
/// The depth image of `frame`: 32FC1 [m] along the optical axis (REP 118: +Inf beyond far, -Inf nearer than near).
sensor_msgs::Image depthImageMessage(const CameraFrame& frame, const std::string& optical_frame,
                                     const ros::Time& stamp);
/// The pinhole model of `camera` (cameraIntrinsics): no distortion (plumb_bob, D all 0), R identity, P = [K | 0].
sensor_msgs::CameraInfo cameraInfoMessage(const CameraConfig& camera, const std::string& optical_frame,
                                          const ros::Time& stamp);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_CAMERA_MESSAGES_H
