// Control of a running node through services: ~pause (std_srvs/SetBool) and ~save_checkpoint
// (std_srvs/Trigger), served by the node's spinner thread and carried out by its main thread between steps.
#ifndef SNAKE_DDQN_ROS_RUN_CONTROL_H
#define SNAKE_DDQN_ROS_RUN_CONTROL_H

#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>

namespace snake_ddqn
{
/// Pauses the run and saves checkpoints on request. The services only record a request; the main thread
/// acts on it in betweenSteps(), so the simulation and the trainer are never touched from two threads.
class RunControl
{
public:
  /// Writes a checkpoint and returns its path; throws std::exception on failure.
  using SaveFunction = std::function<std::string()>;

  /// Advertises ~pause on `private_nh` and, when `save` is set, ~save_checkpoint. `on_resume` runs in the main
  /// thread after a pause (e.g. to restart the real-time pacing).
  RunControl(ros::NodeHandle& private_nh, SaveFunction save, std::function<void()> on_resume);
  RunControl(const RunControl&) = delete;
  RunControl& operator=(const RunControl&) = delete;

  /// The nodes' stop predicate, called by the main thread between steps: writes a requested checkpoint,
  /// waits while paused (still writing requested checkpoints) and returns `should_stop()`.
  bool betweenSteps(const std::function<bool()>& should_stop);
  /// The run has ended: a waiting or later ~save_checkpoint call answers at once (unsuccessfully).
  void close();

private:
  bool onPause(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response);
  bool onSave(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// In the main thread: carries out a pending save request and wakes its service call.
  void serveSave();

  SaveFunction save_;
  std::function<void()> on_resume_;
  std::mutex mutex_;
  std::condition_variable done_;
  bool paused_ = false;
  bool closed_ = false;
  bool save_requested_ = false;
  long long saves_done_ = 0;  ///< requests carried out so far (a caller waits for its own)
  bool last_save_ok_ = false;
  std::string last_save_message_;
  ros::ServiceServer pause_srv_;
  ros::ServiceServer save_srv_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_RUN_CONTROL_H
