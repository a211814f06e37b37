#include "snake_ddqn/ros/evaluation_node.h"

#include <array>
#include <exception>

#include "snake_ddqn/EpisodeResult.h"
#include "snake_ddqn/EvaluationReport.h"
#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/ros/node_policy.h"
#include "snake_ddqn/ros/node_main.h"

namespace snake_ddqn
{
namespace
{
/// The fields that EpisodeResult and EvaluationReport share: when, which terrain, which policy.
template <class Msg>
Msg evaluationMessage(const ros::Time& stamp, const std::string& terrain, const std::string& policy)
{
  Msg msg;
  msg.header.stamp = stamp;
  msg.terrain = terrain;
  msg.policy = policy;
  return msg;
}
}  // namespace

EvaluationNode::EvaluationNode(const ros::NodeHandle& nh, const EvaluateNodeParams& params) : nh_(nh), params_(params)
{
  requireFixedTerrain(params_, "rosparam " + ros::names::resolve("~"));
  task_ = makeTask(params_);
  installGoalDetector(params_, { task_.get() });
  policy_ = loadNodePolicy(params_.policy, params_.checkpoint, params_.heuristic_threshold, task_->encoder(),
                           task_->actionCount(), task_->sensingRecord(), params_);
  try
  {
    checkEvaluationOutputDir(params_.output_dir);  // fails now, not after every episode has run
  }
  catch (const std::runtime_error& e)
  {
    throw ConfigError("rosparam " + ros::names::resolve("~output_dir") + ": " + e.what());
  }
  display_ = std::make_unique<SnakeDisplay>(nh_, params_);
  display_->attach(*task_);
  if (task_->navigator())
    navigation_ = std::make_unique<NavigationPublisher>(nh_, params_.world_frame);
  episode_pub_ = nh_.advertise<snake_ddqn::EpisodeResult>("evaluation/episode", 100);
  summary_pub_ = nh_.advertise<snake_ddqn::EvaluationReport>("evaluation/summary", 1, /*latch=*/true);
  ros::NodeHandle private_nh("~");
  control_ = std::make_unique<RunControl>(private_nh, RunControl::SaveFunction(), [this] { display_->restartPacing(); });
}

EvaluationNode::~EvaluationNode()
{
  if (task_ && display_)
    display_->detach(*task_);
}

std::string EvaluationNode::csvStem() const
{
  return params_.terrain_name;
}

EvaluationSummary EvaluationNode::run(const std::function<bool()>& should_stop)
{
  EvaluationConfig config;
  config.episodes = params_.episodes;
  config.seed = params_.seed;
  config.max_episode_steps = params_.training.max_episode_steps;
  Evaluator evaluator(*task_, *policy_, config);
  if (params_.wait_for_subscribers > 0.0 && !waitForSubscriber(episode_pub_, params_.wait_for_subscribers))
    ROS_WARN("no subscriber to %s after %.1f s: starting anyway", episode_pub_.getTopic().c_str(),
             params_.wait_for_subscribers);
  const std::vector<EpisodeOutcome> outcomes =
      evaluator.run([this](const EpisodeOutcome& outcome) { publishEpisode(outcome); },
                    [this, &should_stop] {
                      publishNavigation();
                      return control_->betweenSteps(should_stop);
                    });
  const EvaluationSummary summary = summarize(outcomes);
  writeEvaluationCsv(params_.output_dir, csvStem(), params_.terrain_name, params_.policy, outcomes, summary);
  ROS_INFO("wrote %s/%s_episodes.csv and %s_summary.csv", params_.output_dir.c_str(), csvStem().c_str(),
           csvStem().c_str());
  publishSummary(summary);
  return summary;
}

void EvaluationNode::publishNavigation()
{
  const Navigator* navigator = task_->navigator();
  // Asked after every action and before every episode: once per action, the map and the plan that the next
  // action steers by (none before the first episode's reset, whose search counts as the first plan; the
  // same action not twice, between episodes).
  if (!navigation_ || !navigator || navigator->counts().plans == 0)
    return;
  const std::array<double, 3> action{ task_->simTime(), task_->goalX(), task_->goalY() };
  if (action == published_action_)
    return;
  published_action_ = action;
  navigation_->publish(*navigator, display_->stamp());
}

void EvaluationNode::publishSummary(const EvaluationSummary& s)
{
  auto msg = evaluationMessage<snake_ddqn::EvaluationReport>(display_->stamp(), params_.terrain_name, params_.policy);
  msg.episodes = static_cast<uint32_t>(s.episodes);
  msg.episodes_requested = static_cast<uint32_t>(params_.episodes);
  msg.successes = static_cast<uint32_t>(s.successes);
  msg.failures = static_cast<uint32_t>(s.failures);
  msg.efficiency = s.efficiency;
  msg.mean_reward = s.mean_reward;
  msg.mean_steps = s.mean_steps;
  msg.mean_success_steps = s.mean_success_steps;
  msg.total_sim_time = s.total_sim_time;
  msg.total_wall_time = s.total_wall_time;
  msg.mean_collision_steps = s.mean_collision_steps;
  msg.summary_file = params_.output_dir + "/" + csvStem() + "_summary.csv";
  summary_pub_.publish(msg);
  // The node ends right after: give connected subscribers a second to receive it before the publisher goes.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(1.0);
  while (summary_pub_.getNumSubscribers() > 0 && ros::WallTime::now() < deadline && !nodeShouldStop())
    ros::WallDuration(0.05).sleep();
}

void EvaluationNode::publishEpisode(const EpisodeOutcome& o)
{
  auto msg = evaluationMessage<snake_ddqn::EpisodeResult>(display_->stamp(), params_.terrain_name, params_.policy);
  msg.episode = static_cast<uint32_t>(o.episode);
  msg.seed = o.seed;
  msg.reached_goal = o.reached_goal;
  msg.failed = o.failed;
  msg.steps = static_cast<uint32_t>(o.steps);
  msg.reward = o.reward;
  msg.sim_time = o.sim_time;
  msg.wall_time = o.wall_time;
  msg.final_distance = o.final_distance;
  msg.collision_steps = static_cast<uint32_t>(o.collision_steps);
  msg.ended_by_contact = o.ended_by_contact;
  episode_pub_.publish(msg);
  ROS_INFO("%s %s episode %d/%d: %s in %d steps, reward %.2f, %.1f s simulated, %.2f s wall",
           params_.terrain_name.c_str(), params_.policy.c_str(), o.episode, params_.episodes,
           o.reached_goal ? "goal" : (o.failed ? "FAILED (physics)" : "no goal"), o.steps, o.reward, o.sim_time,
           o.wall_time);
}

int runEvaluateNode()
{
  return runNode<EvaluationNode, EvaluateNodeParams>("evaluate_node", evaluateNodeParamsFromYaml, [](EvaluationNode& node) {
    const EvaluationSummary s = node.run(nodeShouldStop);
    ROS_INFO("%s policy on %s: %d episodes, efficiency %.0f %% (%d reached the goal, %d physics failures), "
             "mean reward %.2f, mean steps %.1f, total %.1f s simulated / %.1f s wall%s",
             node.policyName().c_str(), node.csvStem().c_str(), s.episodes, 100.0 * s.efficiency, s.successes,
             s.failures, s.mean_reward, s.mean_steps, s.total_sim_time, s.total_wall_time,
             stopSignalReceived() ? " (stopped on request: fewer episodes than asked)" : "");
  });
}

}  // namespace snake_ddqn
