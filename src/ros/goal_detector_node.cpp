#include "snake_ddqn/ros/goal_detector_node.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "snake_ddqn/GoalDetectionStamped.h"
#include "snake_ddqn/ros/node_main.h"
#include "snake_ddqn/ros/perception_messages.h"
#include "snake_ddqn/ros/stop_signal.h"

namespace snake_ddqn
{
namespace
{
constexpr double kErrorLogPeriod = 10.0;  ///< a frame the node cannot read is logged at most this often [s wall]
}  // namespace

GoalDetectorNode::GoalDetectorNode(const ros::NodeHandle& nh, const GoalDetectorNodeParams& params)
  : params_(params)
  , detector_(makeGoalDetector(params))
  , pairing_(static_cast<std::size_t>(params.queue_size))
  , image_transport_(nh)
{
  ros::NodeHandle node(nh);
  detection_pub_ = node.advertise<snake_ddqn::GoalDetectionStamped>("snake/goal_detection", 10);
  const std::uint32_t queue = static_cast<std::uint32_t>(params.queue_size);
  colour_sub_ = image_transport_.subscribeCamera("snake/camera/image_raw", queue, &GoalDetectorNode::onColour, this);
  depth_sub_ = image_transport_.subscribe("snake/camera/depth/image_raw", queue, &GoalDetectorNode::onDepth, this);
  ROS_INFO("goal_detector_node: %s detector on %s + %s and %s, detections on %s", params.detector.c_str(),
           colour_sub_.getTopic().c_str(), colour_sub_.getInfoTopic().c_str(), depth_sub_.getTopic().c_str(),
           detection_pub_.getTopic().c_str());
}

void GoalDetectorNode::onColour(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto pair = pairing_.addA(image->header.stamp.toNSec(), Colour(image, info)))
    detect(pair->first, pair->second);
}

void GoalDetectorNode::onDepth(const sensor_msgs::ImageConstPtr& depth)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto pair = pairing_.addB(depth->header.stamp.toNSec(), depth))
    detect(pair->first, pair->second);
}

void GoalDetectorNode::detect(const Colour& colour, const sensor_msgs::ImageConstPtr& depth)
{
  const sensor_msgs::Image& image = *colour.first;
  const sensor_msgs::CameraInfo& info = *colour.second;
  if (std::any_of(info.D.begin(), info.D.end(), [](double d) { return d != 0.0; }))
    ROS_WARN_ONCE("goal_detector_node: the camera info has distortion (%s), which the detector does not undo: "
                  "feed it rectified images (image_proc's image_rect_color)", info.distortion_model.c_str());
  const auto reject = [&](const std::exception& e) {
    ++rejected_;
    ROS_ERROR_THROTTLE(kErrorLogPeriod, "goal_detector_node: frame %.9f not detected (%lld so far): %s",
                       image.header.stamp.toSec(), rejected_, e.what());
  };
  try
  {
    const CameraConfig camera = cameraConfigFromInfo(info, params_.mount_and_plant);
    const CameraFrame frame = cameraFrameFromImages(image, *depth, camera);
    detection_pub_.publish(goalDetectionMessage(detector_->detect(frame, camera), image.header));
    ++published_;
  }
  catch (const CameraMessageError& e)
  {
    reject(e);
  }
  catch (const std::invalid_argument& e)
  {
    // The detector's refusal of a frame it cannot read: the learned network takes only the image size it was
    // trained on, and a robot's camera may send another. Counted like an unreadable message, never a crash.
    reject(e);
  }
}

void GoalDetectorNode::run(const std::function<bool()>& should_stop)
{
  while (!should_stop())
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::lock_guard<std::mutex> lock(mutex_);
  ROS_INFO("goal_detector_node: %lld detections published; %lld frames unreadable; %lld colour and %lld depth "
           "images dropped without a partner of their stamp",
           published_, rejected_, pairing_.droppedA(), pairing_.droppedB());
}

int runGoalDetectorNode()
{
  return runNode<GoalDetectorNode, GoalDetectorNodeParams>("goal_detector_node", goalDetectorNodeParamsFromYaml,
                                                           [](GoalDetectorNode& node) { node.run(nodeShouldStop); });
}

}  // namespace snake_ddqn
