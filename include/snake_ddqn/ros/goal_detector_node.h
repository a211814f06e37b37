// goal_detector_node: finds the goal in any camera's images. In: sensor_msgs/Image + CameraInfo on
// snake/camera/image_raw and snake/camera/camera_info (image_transport), the depth image registered to it on
// snake/camera/depth/image_raw (32FC1 [m] or 16UC1 [mm]). Out: snake_ddqn/GoalDetectionStamped on snake/goal_detection,
// one per colour image that met a depth image of the identical stamp, with the colour image's header. The
// simulator's camera and a robot's feed it alike; remap the topics to a device's (docs/vision.md).
#ifndef SNAKE_DDQN_ROS_GOAL_DETECTOR_NODE_H
#define SNAKE_DDQN_ROS_GOAL_DETECTOR_NODE_H

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <functional>
#include <memory>
#include <mutex>
#include <utility>

#include "snake_ddqn/rl/perception/goal_detector.h"
#include "snake_ddqn/ros/goal_detector_params.h"
#include "snake_ddqn/ros/stamp_pairing.h"

namespace snake_ddqn
{
/// Wires a GoalDetector to a camera's topics (topics relative to `nh`'s namespace, remappable).
class GoalDetectorNode
{
public:
  /// Builds the detector (makeGoalDetector) and subscribes; ConfigError for a detector it cannot build.
  GoalDetectorNode(const ros::NodeHandle& nh, const GoalDetectorNodeParams& params);
  GoalDetectorNode(const GoalDetectorNode&) = delete;
  GoalDetectorNode& operator=(const GoalDetectorNode&) = delete;
  /// Waits (the callbacks run on the spinner) until `should_stop`; then logs the frames' counts.
  void run(const std::function<bool()>& should_stop);

private:
  using Colour = std::pair<sensor_msgs::ImageConstPtr, sensor_msgs::CameraInfoConstPtr>;
  void onColour(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info);
  void onDepth(const sensor_msgs::ImageConstPtr& depth);
  /// Detects and publishes; a frame it cannot read is counted and logged (throttled), not published.
  void detect(const Colour& colour, const sensor_msgs::ImageConstPtr& depth);

  GoalDetectorNodeParams params_;
  std::unique_ptr<GoalDetector> detector_;
  std::mutex mutex_;  ///< the pairing and the counts (callbacks and run())
  StampPairing<Colour, sensor_msgs::ImageConstPtr> pairing_;
  long long published_ = 0;  ///< detections published
  long long rejected_ = 0;   ///< pairs whose messages a detector cannot read (encoding, size, camera info)
  image_transport::ImageTransport image_transport_;
  image_transport::CameraSubscriber colour_sub_;
  image_transport::Subscriber depth_sub_;
  ros::Publisher detection_pub_;
};

/// goal_detector_node's main after ros::init (NoSigintHandler); the exit codes of common/exit_codes.h.
int runGoalDetectorNode();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_GOAL_DETECTOR_NODE_H
