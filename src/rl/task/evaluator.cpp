#include "snake_ddqn/rl/task/evaluator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "snake_ddqn/rl/obstacles/avoider_policy.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
HeuristicPolicy::HeuristicPolicy(double threshold_deg) : threshold_deg_(threshold_deg)
{
  if (!(threshold_deg >= 0.0 && threshold_deg <= 180.0))
    throw ConfigError("heuristic policy: threshold " + std::to_string(threshold_deg) +
                      " [deg] is invalid: expected a number in [0, 180]");
}

int HeuristicPolicy::selectAction(const Observation& observation, const EnvironmentInfo& info)
{
  if (!info.beta_deg && observation.size() < 1)
    throw std::invalid_argument("heuristic policy: no beta and no beta bin to steer by");
  const double beta_deg = info.beta_deg ? *info.beta_deg : binCentreDegrees(observation[0]);
  if (beta_deg > threshold_deg_)
    return static_cast<int>(Gait::LEFT_SERPENTINE);
  if (beta_deg < -threshold_deg_)
    return static_cast<int>(Gait::RIGHT_SERPENTINE);
  return static_cast<int>(Gait::RECTILINEAR);
}

SensedGoalPolicy::SensedGoalPolicy(std::unique_ptr<Policy> inner) : inner_(std::move(inner))
{
  if (!inner_)
    throw std::invalid_argument("SensedGoalPolicy: no policy to steer");
}

int SensedGoalPolicy::selectAction(const Observation& observation, const EnvironmentInfo& info)
{
  if (!info.sensed_goal)
    throw std::logic_error("policy '" + name() + "' steers by camera sensing, which the environment does not have");
  EnvironmentInfo sensed = info;
  sensed.beta_deg = info.sensed_goal->beta_deg.value_or(kSearchBetaDeg);
  sensed.goal_distance = std::numeric_limits<double>::infinity();
  return inner_->selectAction(observation, sensed);
}

RandomPolicy::RandomPolicy(int action_count) : action_count_(action_count)
{
  if (action_count < 1)
    throw ConfigError("random policy: action count " + std::to_string(action_count) + " is invalid: expected >= 1");
}

void RandomPolicy::beginEpisode(std::uint64_t episode_seed)
{
  // A different stream from the environment's reset, which uses the same episode seed.
  generator_.seed(episode_seed ^ 0x5bd1e9955bd1e995ULL);
}

int RandomPolicy::selectAction(const Observation& /*observation*/, const EnvironmentInfo& /*info*/)
{
  return std::uniform_int_distribution<int>(0, action_count_ - 1)(generator_);
}

FunctionPolicy::FunctionPolicy(std::string name, Select select)
  : name_(std::move(name)), select_(std::move(select))
{
  if (!select_)
    throw std::invalid_argument("FunctionPolicy '" + name_ + "': empty function");
}

std::uint64_t episodeSeed(std::uint64_t seed, int index)
{
  // splitmix64 of (seed, index): a bijection per seed with good avalanche.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

EvaluationSummary summarize(const std::vector<EpisodeOutcome>& outcomes)
{
  EvaluationSummary summary;
  summary.episodes = static_cast<int>(outcomes.size());
  summary.mean_success_steps = std::numeric_limits<double>::quiet_NaN();
  if (outcomes.empty())
    return summary;
  double reward = 0.0;
  double steps = 0.0;
  double success_steps = 0.0;
  double collision_steps = 0.0;
  for (const auto& outcome : outcomes)
  {
    collision_steps += outcome.collision_steps;
    summary.successes += outcome.reached_goal ? 1 : 0;
    success_steps += outcome.reached_goal ? outcome.steps : 0;
    summary.failures += outcome.failed ? 1 : 0;
    reward += outcome.reward;
    steps += outcome.steps;
    summary.total_sim_time += outcome.sim_time;
    summary.total_wall_time += outcome.wall_time;
  }
  const double n = static_cast<double>(outcomes.size());
  summary.efficiency = summary.successes / n;
  summary.mean_reward = reward / n;
  summary.mean_steps = steps / n;
  summary.mean_collision_steps = collision_steps / n;
  summary.mean_success_steps =
      summary.successes ? success_steps / summary.successes : std::numeric_limits<double>::quiet_NaN();
  return summary;
}

Evaluator::Evaluator(Environment& environment, Policy& policy, const EvaluationConfig& config)
  : environment_(environment), policy_(policy), config_(config)
{
  if (config_.episodes < 1)
    throw ConfigError("evaluation: episodes " + std::to_string(config_.episodes) + " is invalid: expected >= 1");
  if (config_.max_episode_steps < 1)
    throw ConfigError("evaluation: max_episode_steps " + std::to_string(config_.max_episode_steps) +
                      " is invalid: expected >= 1");
}

EpisodeOutcome Evaluator::runEpisode(int episode, const StopPredicate& should_stop)
{
  EpisodeOutcome outcome = runSeededEpisode(episodeSeed(config_.seed, episode - 1), should_stop);
  outcome.episode = episode;
  return outcome;
}

EpisodeOutcome Evaluator::runSeededEpisode(std::uint64_t seed, const StopPredicate& should_stop)
{
  using Clock = std::chrono::steady_clock;
  EpisodeOutcome outcome;
  outcome.seed = seed;

  const auto wall_start = Clock::now();
  policy_.beginEpisode(outcome.seed);
  Observation observation = environment_.reset(outcome.seed);
  const EnvironmentInfo start = environment_.info();
  const std::optional<double> sim_start = start.sim_time;
  if (start.sensed_goal)
  {
    outcome.sensing = SensingCounts{};
    outcome.sensing->seen_at_start = start.sensed_goal->actions_since_seen == 0;
  }
  while (outcome.steps < config_.max_episode_steps)
  {
    const EnvironmentInfo info = outcome.steps == 0 ? start : environment_.info();
    if (outcome.sensing && info.sensed_goal && info.sensed_goal->actions_since_seen == 0)
    {
      ++outcome.sensing->actions_seen;
      if (outcome.sensing->first_seen_action < 0)
        outcome.sensing->first_seen_action = outcome.steps;
    }
    const int action = policy_.selectAction(observation, info);
    if (action < 0 || action >= environment_.actionCount())
      throw std::logic_error("policy '" + policy_.name() + "' chose action " + std::to_string(action) +
                             " outside [0, " + std::to_string(environment_.actionCount()) + ")");
    StepResult result = environment_.step(action);
    outcome.actions.push_back(action);
    ++outcome.steps;
    outcome.reward += result.reward;
    outcome.collision_steps += result.collided ? 1 : 0;
    observation = std::move(result.next_observation);
    if (result.failed)
    {
      outcome.failed = true;
      break;
    }
    if (result.terminated)
    {
      outcome.ended_by_contact = result.ended_by_contact;
      outcome.reached_goal = !result.ended_by_contact;
      break;
    }
    if (result.truncated)
      break;
    if (should_stop && should_stop())
    {
      outcome.interrupted = true;
      break;
    }
  }
  const EnvironmentInfo end = environment_.info();
  outcome.sim_time = sim_start && end.sim_time ? *end.sim_time - *sim_start : 0.0;
  outcome.final_distance = end.goal_distance.value_or(std::numeric_limits<double>::quiet_NaN());
  outcome.navigation = end.navigation;
  outcome.wall_time = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return outcome;
}

std::vector<EpisodeOutcome> Evaluator::run(const EpisodeCallback& on_episode, const StopPredicate& should_stop)
{
  std::vector<EpisodeOutcome> outcomes;
  for (int episode = 1; episode <= config_.episodes; ++episode)
  {
    if (should_stop && should_stop())
      break;
    EpisodeOutcome outcome = runEpisode(episode, should_stop);
    if (outcome.interrupted)
      break;
    outcomes.push_back(outcome);
    if (on_episode)
      on_episode(outcomes.back());
  }
  return outcomes;
}

std::unique_ptr<Policy> makeBaselinePolicy(const std::string& name, int action_count, double heuristic_threshold_deg,
                                           GoalSensing sensing)
{
  std::unique_ptr<Policy> steering;
  if (name == "heuristic")
    steering = std::make_unique<HeuristicPolicy>(heuristic_threshold_deg);
  else if (name == "avoider")
    steering = std::make_unique<ReactiveAvoiderPolicy>(heuristic_threshold_deg);
  else if (name == "random")
    return std::make_unique<RandomPolicy>(action_count);
  else
    throw ConfigError("policy '" + name + "' is not a baseline: expected heuristic, avoider or random");
  if (sensing == GoalSensing::CAMERA)
    return std::make_unique<SensedGoalPolicy>(std::move(steering));
  return steering;
}

namespace
{
std::string number(double value)
{
  if (std::isnan(value))
    return "nan";
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

/// The columns every per-episode CSV starts with: terrain,policy,episode,seed, and the comma after them.
std::ostringstream episodeRowStart(const std::string& terrain, const std::string& policy,
                                   const EpisodeOutcome& outcome)
{
  std::ostringstream row;
  row << terrain << ',' << policy << ',' << outcome.episode << ',' << outcome.seed << ',';
  return row;
}

void writeAtomically(const std::filesystem::path& path, const std::string& text)
{
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(temporary.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out)
      throw std::runtime_error(temporary.string() + ": write failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error)
    throw std::runtime_error(path.string() + ": cannot rename from " + temporary.string() + ": " + error.message());
}
}  // namespace

std::string episodeCsvHeader()
{
  return "terrain,policy,episode,seed,reached_goal,failed,steps,reward,sim_time,wall_time,final_distance,"
         "collision_steps";
}

std::string episodeCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome)
{
  std::ostringstream row = episodeRowStart(terrain, policy, outcome);
  row << (outcome.reached_goal ? 1 : 0) << ',' << (outcome.failed ? 1 : 0) << ',' << outcome.steps << ','
      << number(outcome.reward) << ',' << number(outcome.sim_time) << ',' << number(outcome.wall_time) << ','
      << number(outcome.final_distance) << ',' << outcome.collision_steps;
  return row.str();
}

std::string summaryCsvHeader()
{
  return "terrain,policy,episodes,successes,failures,efficiency,mean_reward,mean_steps,mean_success_steps,"
         "total_sim_time,total_wall_time,mean_collision_steps";
}

std::string summaryCsvRow(const std::string& terrain, const std::string& policy, const EvaluationSummary& summary)
{
  std::ostringstream row;
  row << terrain << ',' << policy << ',' << summary.episodes << ',' << summary.successes << ','
      << summary.failures << ',' << number(summary.efficiency) << ',' << number(summary.mean_reward) << ','
      << number(summary.mean_steps) << ',' << number(summary.mean_success_steps) << ','
      << number(summary.total_sim_time) << ',' << number(summary.total_wall_time) << ','
      << number(summary.mean_collision_steps);
  return row.str();
}

std::string navigationCsvHeader()
{
  return "terrain,policy,episode,seed,plans,fallback_actions,recoveries,grid_path_actions";
}

std::string navigationCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome)
{
  if (!outcome.navigation)
    throw std::invalid_argument("navigationCsvRow: episode " + std::to_string(outcome.episode) +
                                " has no navigation counts (the planner was off)");
  std::ostringstream row = episodeRowStart(terrain, policy, outcome);
  row << outcome.navigation->plans << ',' << outcome.navigation->fallback_actions << ','
      << outcome.navigation->recoveries << ',' << outcome.navigation->grid_path_actions;
  return row.str();
}

std::string sensingCsvHeader()
{
  return "terrain,policy,episode,seed,seen_at_start,first_seen_action,actions_seen";
}

std::string sensingCsvRow(const std::string& terrain, const std::string& policy, const EpisodeOutcome& outcome)
{
  if (!outcome.sensing)
    throw std::invalid_argument("sensingCsvRow: episode " + std::to_string(outcome.episode) +
                                " has no sensing counts (goal_sensing simulator)");
  std::ostringstream row = episodeRowStart(terrain, policy, outcome);
  row << (outcome.sensing->seen_at_start ? 1 : 0) << ',' << outcome.sensing->first_seen_action << ','
      << outcome.sensing->actions_seen;
  return row.str();
}

void checkEvaluationOutputDir(const std::string& dir)
{
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir + ": cannot create the output directory: " + error.message());
  // Named per process and call: the five evaluate_nodes of evaluate_all.launch share one output directory.
  static std::atomic<unsigned> probe_count{ 0 };
  const std::filesystem::path probe = std::filesystem::path(dir) / (".write_probe." + std::to_string(::getpid()) +
                                                                    "." + std::to_string(probe_count++) + ".csv");
  writeAtomically(probe, episodeCsvHeader() + "\n");
  std::filesystem::remove(probe, error);
}

void writeEvaluationCsv(const std::string& dir, const std::string& stem, const std::string& terrain,
                        const std::string& policy, const std::vector<EpisodeOutcome>& outcomes,
                        const EvaluationSummary& summary)
{
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir + ": cannot create the output directory: " + error.message());
  std::string episodes = episodeCsvHeader() + "\n";
  for (const auto& outcome : outcomes)
    episodes += episodeCsvRow(terrain, policy, outcome) + "\n";
  writeAtomically(std::filesystem::path(dir) / (stem + "_episodes.csv"), episodes);
  writeAtomically(std::filesystem::path(dir) / (stem + "_summary.csv"),
                  summaryCsvHeader() + "\n" + summaryCsvRow(terrain, policy, summary) + "\n");
  using RowOf = std::string (*)(const std::string&, const std::string&, const EpisodeOutcome&);
  const auto write_rows = [&](const char* suffix, const std::string& header, RowOf row_of) {
    std::string text = header + "\n";
    for (const auto& outcome : outcomes)
      text += row_of(terrain, policy, outcome) + "\n";
    writeAtomically(std::filesystem::path(dir) / (stem + suffix), text);
  };
  if (!outcomes.empty() && outcomes.front().navigation)
    write_rows("_navigation.csv", navigationCsvHeader(), navigationCsvRow);
  if (!outcomes.empty() && outcomes.front().sensing)
    write_rows("_sensing.csv", sensingCsvHeader(), sensingCsvRow);
}

}  // namespace snake_ddqn
