#include "snake_ddqn/ros/run_control.h"

#include <chrono>
#include <exception>
#include <thread>

namespace snake_ddqn
{
namespace
{
/// How long a ~save_checkpoint call waits for the main thread to reach the end of a step [s wall].
constexpr double kSaveTimeoutS = 120.0;
constexpr auto kPausePoll = std::chrono::milliseconds(20);
}  // namespace

RunControl::RunControl(ros::NodeHandle& private_nh, SaveFunction save, std::function<void()> on_resume)
  : save_(std::move(save)), on_resume_(std::move(on_resume))
{
  pause_srv_ = private_nh.advertiseService("pause", &RunControl::onPause, this);
  if (save_)
    save_srv_ = private_nh.advertiseService("save_checkpoint", &RunControl::onSave, this);
}

bool RunControl::onPause(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response)
{
  std::lock_guard<std::mutex> lock(mutex_);
  response.success = true;
  response.message = request.data == paused_ ? (paused_ ? "already paused" : "already running")
                                             : (request.data ? "paused" : "resumed");
  paused_ = request.data;
  return true;
}

bool RunControl::onSave(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response)
{
  std::unique_lock<std::mutex> lock(mutex_);
  save_requested_ = true;
  const long long wanted = saves_done_ + 1;
  const bool answered = done_.wait_for(lock, std::chrono::duration<double>(kSaveTimeoutS),
                                       [&] { return saves_done_ >= wanted || closed_; });
  if (saves_done_ < wanted && closed_)
  {
    response.success = false;
    response.message = "the run has ended (it wrote its last checkpoint as it ended)";
    return true;
  }
  if (!answered)
  {
    response.success = false;
    response.message = "the node did not reach the end of a step within " + std::to_string(kSaveTimeoutS) + " s";
    return true;
  }
  response.success = last_save_ok_;
  response.message = last_save_message_;
  return true;
}

void RunControl::serveSave()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!save_requested_)
      return;
    save_requested_ = false;
  }
  bool ok = false;
  std::string message;
  try
  {
    message = "wrote " + save_();
    ok = true;
    ROS_INFO("%s (~save_checkpoint)", message.c_str());
  }
  catch (const std::exception& e)
  {
    message = e.what();
    ROS_ERROR("~save_checkpoint failed: %s", e.what());
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_save_ok_ = ok;
    last_save_message_ = message;
    ++saves_done_;
  }
  done_.notify_all();
}

void RunControl::close()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  done_.notify_all();
}

bool RunControl::betweenSteps(const std::function<bool()>& should_stop)
{
  serveSave();
  bool was_paused = false;
  for (;;)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!paused_)
        break;
    }
    if (should_stop())
      return true;
    if (!was_paused)
      ROS_INFO("paused (~pause false resumes)");
    was_paused = true;
    serveSave();
    std::this_thread::sleep_for(kPausePoll);
  }
  if (was_paused)
  {
    ROS_INFO("resumed");
    if (on_resume_)
      on_resume_();
  }
  return should_stop();
}

}  // namespace snake_ddqn
