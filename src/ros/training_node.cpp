#include "snake_ddqn/ros/training_node.h"

#include <cmath>
#include <exception>

#include "snake_ddqn/TrainingProgress.h"
#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/ros/node_main.h"

namespace snake_ddqn
{
TrainingNode::TrainingNode(const ros::NodeHandle& nh, const TrainNodeParams& params) : nh_(nh), params_(params)
{
  task_ = makeTrainingTask(params_);
  validation_task_ = makeValidationTask(params_);
  installGoalDetector(params_, { task_.get(), validation_task_.get() });
  trainer_ = std::make_unique<Trainer>(params_.agent, params_.training, *task_, validation_task_.get());
  if (params_.resume)
  {
    try
    {
      trainer_->resume(params_.resume_checkpoint);
    }
    catch (const ConfigError& e)
    {
      throw ConfigError("rosparam " + ros::names::resolve("~resume") + ": " + e.what());
    }
    ROS_INFO("resumed from %s: %d episodes (%d ended by a physics blow-up), %lld steps done, epsilon %.4f",
             params_.resume_checkpoint.c_str(), trainer_->episode(), trainer_->failedEpisodes(),
             trainer_->totalSteps(), trainer_->epsilon());
  }
  // The run directory: locked, never overwritten without ~resume, probe-written (a full disk fails now).
  OutputDirReport report;
  try
  {
    trainer_->setRunConfig(params_.RunConfig::describe());  // run_config.yaml, for snake_export_policy
    report = trainer_->openOutputDir();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError("rosparam " + ros::names::resolve("~output_dir") + ": " + e.what());
  }
  for (const std::string& name : report.removed_temporaries)
    ROS_WARN("removed %s/%s, a checkpoint copy left half-written by a killed process", params_.output_dir.c_str(),
             name.c_str());
  if (report.episode_rows_dropped > 0 || report.step_rows_dropped > 0 || report.validation_rows_dropped > 0)
    ROS_WARN("dropped %d rows of episodes.csv, %lld of steps.csv and %d of validation.csv written after the "
             "checkpoint: those episodes run again from the checkpoint",
             report.episode_rows_dropped, report.step_rows_dropped, report.validation_rows_dropped);
  // Everything that can fail on bad input has run: now the node shows itself.
  display_ = std::make_unique<SnakeDisplay>(nh_, params_);
  display_->attach(*task_);
  progress_pub_ = nh_.advertise<snake_ddqn::TrainingProgress>("training/progress", 100);
  trainer_->setEpisodeCallback([this](const EpisodeRecord& record) { publishProgress(record); });
  trainer_->setValidationCallback([](const ValidationRecord& v) {
    ROS_INFO("validation after episode %d: %d of %d greedy episodes reached the goal, mean reward %.2f, mean "
             "steps %.1f%s",
             v.episode, v.successes, v.episodes, v.mean_reward, v.mean_steps, v.new_best ? ", new best: best.pt" : "");
  });
  ros::NodeHandle private_nh("~");
  control_ = std::make_unique<RunControl>(
      private_nh,
      [this] {
        const std::string path = trainer_->outputDir() + "/latest.pt";
        trainer_->saveCheckpoint(path);
        return path;
      },
      [this] { display_->restartPacing(); });
}

TrainingNode::~TrainingNode()
{
  if (task_ && display_)
    display_->detach(*task_);
}

StopReason TrainingNode::run(const std::function<bool()>& should_stop)
{
  if (params_.wait_for_subscribers > 0.0 && !waitForSubscriber(progress_pub_, params_.wait_for_subscribers))
    ROS_WARN("no subscriber to %s after %.1f s: starting anyway", progress_pub_.getTopic().c_str(),
             params_.wait_for_subscribers);
  // However the run ends, a waiting ~save_checkpoint call is answered.
  struct Closer
  {
    RunControl& control;
    ~Closer() { control.close(); }
  } closer{ *control_ };
  return trainer_->run([this, &should_stop] { return control_->betweenSteps(should_stop); });
}

void TrainingNode::publishProgress(const EpisodeRecord& r)
{
  snake_ddqn::TrainingProgress msg;
  msg.header.stamp = display_->stamp();
  msg.terrain = params_.terrain_name;
  msg.episode = static_cast<uint32_t>(r.episode);
  msg.total_steps = static_cast<uint64_t>(r.total_steps);
  msg.epsilon = r.epsilon;
  msg.episode_reward = r.reward;
  msg.episode_steps = static_cast<uint32_t>(r.steps);
  msg.reached_goal = r.reached_goal;
  msg.failed = r.failed;
  msg.interrupted = r.interrupted;
  msg.new_best = r.new_best;
  msg.mean_loss = r.mean_loss;
  msg.mean_max_q = r.mean_max_q;
  msg.rolling_mean_reward = r.rolling_mean_reward;
  msg.rolling_mean_steps = r.rolling_mean_steps;
  msg.rolling_window = static_cast<uint32_t>(r.rolling_window);
  msg.episode_wall_time = r.wall_time;
  msg.episode_sim_time = r.sim_time;
  msg.wall_time = r.total_wall_time;
  msg.sim_time = r.total_sim_time;
  progress_pub_.publish(msg);
  if (r.failed)
    ROS_WARN("episode %d: ended after %d steps because the physics blew up (NaN or an absurd speed: check the "
             "terrain and gait definitions); %d such episodes so far, training goes on",
             r.episode, r.steps, r.failed_episodes);
  ROS_INFO("episode %d: %s in %d steps, reward %.2f, epsilon %.3f, loss %.4g, rolling reward %.2f / steps %.1f "
           "over %d%s",
           r.episode, r.reached_goal ? "goal" : (r.failed ? "FAILED (physics)" : "no goal"), r.steps, r.reward,
           r.epsilon, r.mean_loss, r.rolling_mean_reward, r.rolling_mean_steps, r.rolling_window,
           r.new_best ? ", new best" : "");
  // Writing checkpoints took wall time: do not race to catch up with the real-time factor.
  display_->restartPacing();
}

int runTrainNode()
{
  return runNode<TrainingNode, TrainNodeParams>("train_node", trainNodeParamsFromYaml, [](TrainingNode& node) {
    const StopReason reason = node.run(nodeShouldStop);
    const Trainer& trainer = node.trainer();
    ROS_INFO("training %s after %d episodes (%d ended by a physics blow-up) and %lld steps; best episode reward "
             "%.2f; latest.pt written in %s",
             reason == StopReason::REQUESTED ? "stopped on request" : "finished", trainer.episode(),
             trainer.failedEpisodes(), trainer.totalSteps(), trainer.bestReward(), trainer.outputDir().c_str());
  });
}

}  // namespace snake_ddqn
