// Runs evaluation episodes of a fixed policy and summarises them as in the paper's Table II. ROS-free and
// torch-free: a learned policy comes in through the Policy interface.
#ifndef SNAKE_DDQN_RL_EVALUATOR_H
#define SNAKE_DDQN_RL_EVALUATOR_H

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/rl/task/environment.h"
#include "snake_ddqn/rl/task/task_config.h"

namespace snake_ddqn
{
/// Chooses an action from the environment's observation and information (Environment::info(), e.g. beta
/// for the heuristic). Not copyable (policies may hold a network or a generator).
class Policy
{
public:
  Policy() = default;
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;
  virtual ~Policy() = default;

  /// Called before each episode with that episode's seed (a stochastic policy re-seeds from it, so an
  /// episode is reproducible on its own).
  virtual void beginEpisode(std::uint64_t /*episode_seed*/) {}
  /// An action index in [0, action_count).
  virtual int selectAction(const Observation& observation, const EnvironmentInfo& info) = 0;
  /// Short name for logs and CSV files, e.g. "heuristic".
  virtual std::string name() const = 0;

protected:
  Policy(Policy&&) = default;  ///< for policies returned by value (GreedyPolicy::load)
  Policy& operator=(Policy&&) = default;
};

/// The goal-seeking baseline: steer towards the goal by beta alone. beta > +threshold: left serpentine,
/// beta < -threshold: right serpentine, else rectilinear (beta = theta - yaw is positive when the goal
/// lies to the left of the heading). Without info.beta_deg it steers by the centre of the observation's
/// beta bin (its first code, Eq. 10 inverted).
class HeuristicPolicy : public Policy
{
public:
  /// The dead band of Table II's baseline [deg]: the 15-degree heuristic.
  static constexpr double kDefaultThresholdDeg = 15.0;
  /// \param threshold_deg dead band around beta = 0 in which the snake goes straight [deg], >= 0
  explicit HeuristicPolicy(double threshold_deg);
  int selectAction(const Observation& observation, const EnvironmentInfo& info) override;
  std::string name() const override { return "heuristic"; }
  double thresholdDeg() const { return threshold_deg_; }

private:
  double threshold_deg_;
};

/// A baseline on camera sensing's footing: `inner` (the heuristic or the avoider) steered by the goal as the
/// observation has it (EnvironmentInfo::sensed_goal), never the simulator's beta. The search rule: turn the way
/// the goal was last seen (its last bearing), else left (kSearchBetaDeg until it is first seen). The camera's
/// detections carry no range into the task, so the goal's distance reads +infinity: the avoider's room is then
/// its clearance (0.6 m), which the true distance never undercuts before the goal radius (1 m) ends the episode.
/// Throws std::logic_error for an environment without sensed_goal (a task without camera sensing).
class SensedGoalPolicy : public Policy
{
public:
  static constexpr double kSearchBetaDeg = 90.0;  ///< [deg]: the goal taken to lie left until first seen
  explicit SensedGoalPolicy(std::unique_ptr<Policy> inner);
  void beginEpisode(std::uint64_t episode_seed) override { inner_->beginEpisode(episode_seed); }
  int selectAction(const Observation& observation, const EnvironmentInfo& info) override;
  std::string name() const override { return inner_->name(); }

private:
  std::unique_ptr<Policy> inner_;
};

/// Uniformly random actions from a generator re-seeded at every episode.
class RandomPolicy : public Policy
{
public:
  explicit RandomPolicy(int action_count);
  void beginEpisode(std::uint64_t episode_seed) override;
  int selectAction(const Observation& observation, const EnvironmentInfo& info) override;
  std::string name() const override { return "random"; }

private:
  int action_count_;
  std::mt19937_64 generator_;
};

/// Wraps any function of the observation and information (tests, tools).
class FunctionPolicy : public Policy
{
public:
  using Select = std::function<int(const Observation&, const EnvironmentInfo&)>;
  FunctionPolicy(std::string name, Select select);
  int selectAction(const Observation& observation, const EnvironmentInfo& info) override
  {
    return select_(observation, info);
  }
  std::string name() const override { return name_; }

private:
  std::string name_;
  Select select_;
};

struct EvaluationConfig
{
  int episodes = 50;            ///< episodes to run, >= 1
  std::uint64_t seed = 2021;    ///< episode i (0-based) resets with episodeSeed(seed, i)
  int max_episode_steps = 100;  ///< an episode is truncated after this many actions (Table I), >= 1
};

/// When camera sensing had the goal in view during an episode, counted at the policy's decisions (the reset's
/// frame and each action's but the last).
struct SensingCounts
{
  bool seen_at_start = false;  ///< the reset's frame saw the goal
  int first_seen_action = -1;  ///< the decision (0-based action index) at which it was first seen; -1: never
  int actions_seen = 0;        ///< decisions taken with the goal seen now
};

/// One evaluation episode.
struct EpisodeOutcome
{
  int episode = 0;             ///< 1-based
  std::uint64_t seed = 0;      ///< the seed its reset used
  bool reached_goal = false;   ///< ended in the terminal state (within the goal radius)
  bool failed = false;         ///< the physics blew up; counts as not reached
  int steps = 0;               ///< actions taken
  double reward = 0.0;         ///< sum of rewards
  double sim_time = 0.0;       ///< simulated time of the episode [s] (0 without EnvironmentInfo::sim_time)
  double wall_time = 0.0;      ///< wall time of the episode [s]
  double final_distance = 0.0; ///< head to goal at the end [m] (NaN without EnvironmentInfo::goal_distance)
  bool interrupted = false;    ///< cut short by a stop request: not a complete evaluation episode
  int collision_steps = 0;     ///< steps in which a link touched an obstacle
  bool ended_by_contact = false;  ///< ended by a contact (TaskConfig::terminate_on_contact); not reached
  std::vector<int> actions;    ///< the actions taken, in order
  /// With the planner (EnvironmentInfo::navigation at the episode's end): its plans, fallbacks, recoveries.
  std::optional<NavigationCounts> navigation;
  /// With camera sensing (EnvironmentInfo::sensed_goal): when the goal was in view.
  std::optional<SensingCounts> sensing;
};

/// The paper's Table II row of one terrain and policy.
struct EvaluationSummary
{
  int episodes = 0;
  int successes = 0;
  int failures = 0;              ///< episodes ended by a physics blow-up
  double efficiency = 0.0;       ///< successes / episodes, in [0, 1]
  double mean_reward = 0.0;
  double mean_steps = 0.0;
  double mean_success_steps = 0.0;  ///< mean steps of the episodes that reached the goal (NaN if none)
  double mean_collision_steps = 0.0;  ///< steps with an obstacle contact per episode
  double total_sim_time = 0.0;   ///< [s]
  double total_wall_time = 0.0;  ///< [s]
};

/// The seed of episode `index` (0-based) of an evaluation seeded with `seed`: a splitmix64 mix, so that
/// neighbouring seeds give unrelated episodes and every policy meets the same starts and goals.
std::uint64_t episodeSeed(std::uint64_t seed, int index);

/// Summary of any list of outcomes (all zero when empty).
EvaluationSummary summarize(const std::vector<EpisodeOutcome>& outcomes);

/// Runs episodes of one policy on one environment: the one greedy-evaluation loop (the learned policy is a
/// GreedyPolicy). Simulated time and final distance come from Environment::info(). Not thread-safe; owns
/// neither.
class Evaluator
{
public:
  /// Called after each episode (e.g. to publish it).
  using EpisodeCallback = std::function<void(const EpisodeOutcome&)>;
  /// Returns true to end the run before the next episode (e.g. on Ctrl-C).
  using StopPredicate = std::function<bool()>;

  /// Throws ConfigError when `config` is out of range.
  Evaluator(Environment& environment, Policy& policy, const EvaluationConfig& config);

  /// Runs one episode (1-based `episode`, seed episodeSeed(config.seed, episode - 1)). `should_stop` is
  /// asked after every step; when it returns true the episode ends at once, marked `interrupted`.
  EpisodeOutcome runEpisode(int episode, const StopPredicate& should_stop = {});
  /// The same from environment.reset(seed), e.g. a seed of a test; the outcome's episode is 0.
  EpisodeOutcome runSeededEpisode(std::uint64_t seed, const StopPredicate& should_stop = {});
  /// Runs config.episodes episodes in order, calling `on_episode` after each; stops early when
  /// `should_stop` returns true (between episodes, or within one, which is then dropped). Returns the
  /// outcomes of the complete episodes.
  std::vector<EpisodeOutcome> run(const EpisodeCallback& on_episode = {}, const StopPredicate& should_stop = {});

  const EvaluationConfig& config() const { return config_; }

private:
  Environment& environment_;
  Policy& policy_;
  EvaluationConfig config_;
};

/// Makes a baseline by name: "heuristic", "avoider" (ReactiveAvoiderPolicy, the same dead band) or "random";
/// throws ConfigError otherwise. With `sensing` camera the heuristic and the avoider steer by what the camera
/// gives the task (SensedGoalPolicy, the same names), so that they meet the learned policy on its footing.
std::unique_ptr<Policy> makeBaselinePolicy(const std::string& name, int action_count, double heuristic_threshold_deg,
                                           GoalSensing sensing = GoalSensing::SIMULATOR);

/// Header of the per-episode CSV: terrain,policy,episode,seed,reached_goal,failed,steps,reward,sim_time,
/// wall_time,final_distance,collision_steps.
std::string episodeCsvHeader();
std::string episodeCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome);
/// Header of the summary CSV: terrain,policy,episodes,successes,failures,efficiency,mean_reward,mean_steps,
/// mean_success_steps,total_sim_time,total_wall_time,mean_collision_steps.
std::string summaryCsvHeader();
std::string summaryCsvRow(const std::string& terrain, const std::string& policy, const EvaluationSummary& summary);

/// Header of the planner's per-episode CSV: terrain,policy,episode,seed,plans,fallback_actions,recoveries,
/// grid_path_actions.
std::string navigationCsvHeader();
/// Throws std::invalid_argument for an outcome without navigation counts.
std::string navigationCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome);

/// Header of camera sensing's per-episode CSV: terrain,policy,episode,seed,seen_at_start,first_seen_action,
/// actions_seen (SensingCounts).
std::string sensingCsvHeader();
/// Throws std::invalid_argument for an outcome without sensing counts.
std::string sensingCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome);

/// Creates `dir` and writes, then removes, a small probe file in it, so that an unwritable output directory
/// is reported before the episodes run rather than after. Throws std::runtime_error naming `dir`.
void checkEvaluationOutputDir(const std::string& dir);

/// Writes `<dir>/<stem>_episodes.csv` (one row per episode) and `<dir>/<stem>_summary.csv` (one row),
/// creating `dir` (the nodes use stem = terrain and one directory per policy, as scripts/make_table2.py and
/// scripts/plot_results.py read them); when the outcomes have navigation counts (the planner on), also
/// `<dir>/<stem>_navigation.csv`, one row per episode (a file of its own: the episodes' columns stay as the
/// scripts read them); with sensing counts (camera sensing) `<dir>/<stem>_sensing.csv` the same way. Each file
/// is written to a temporary name and renamed, so a reader
/// never sees half a file. Throws std::runtime_error naming the file on an I/O error.
void writeEvaluationCsv(const std::string& dir, const std::string& stem, const std::string& terrain,
                        const std::string& policy, const std::vector<EpisodeOutcome>& outcomes,
                        const EvaluationSummary& summary);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_EVALUATOR_H
