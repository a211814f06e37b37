// snake_evaluate: evaluate_node's evaluation without ROS (the same run config, task, policies, Evaluator and
// CSV files), for scripts that run many evaluations side by side and for machines without a master; with
// --paths also every episode's head path, start, goal and obstacles (scripts/plot_paths.py draws them).
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/common/stop_signal.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace
{
struct Args
{
  snake_ddqn::RunSources run;
  std::string out;
  std::string stem;
  std::vector<std::string> policies;
  std::vector<std::string> checkpoints;
  double heuristic_threshold_deg = snake_ddqn::HeuristicPolicy::kDefaultThresholdDeg;
  bool paths = false;
  snake_ddqn::EvaluationConfig evaluation;
};

Args parseArgs(int argc, char** argv)
{
  Args args;
  args.run.config_dir = SNAKE_DDQN_CONFIG_DIR;
  long long seed = static_cast<long long>(args.evaluation.seed);
  snake_ddqn::CommandLine cli(
      "snake_evaluate",
      "  Runs EPISODES episodes of each policy on TERRAIN (task.obstacles of the overrides: among obstacles) and\n"
      "  writes OUT/<policy>/<stem>_episodes.csv and _summary.csv as evaluate_node does; episode i of every\n"
      "  policy starts from the same seed. Policies: checkpoint (greedy, --checkpoint), heuristic, avoider,\n"
      "  random; default checkpoint and heuristic.\n"
      "  exit status: 0 done or stopped by SIGINT/SIGTERM (the complete episodes written), 2 bad arguments or\n"
      "  configuration, 1 any other error");
  cli.text("--out", args.out, "output directory", true, "DIR")
      .text("--terrain", args.run.terrain, "terrain name in terrains.yaml (default " + args.run.terrain + ")", false,
            "NAME")
      .text("--stem", args.stem, "file name stem of the CSVs (default: the terrain)", false, "NAME")
      .list("--policy", args.policies, "a policy to evaluate (repeatable)")
      .list("--checkpoint", args.checkpoints,
            "the learned policy: a policy file or a training checkpoint (default models/best.pt); repeated, an "
            "ensemble acting on the members' mean Q")
      .number("--heuristic-threshold-deg", args.heuristic_threshold_deg, 0.0, 180.0,
              "dead band of the heuristic and the avoider [deg]")
      .integer("--episodes", args.evaluation.episodes, 1, 1000000, "episodes per policy (default 50)")
      .integer("--seed", seed, 0, std::numeric_limits<long long>::max(), "evaluation seed (default 2021)")
      .text("--model", args.run.model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .text("--config-dir", args.run.config_dir, "directory of the config files", false, "DIR")
      .text("--obstacles-file", args.run.obstacles_file, "obstacle layouts (default config/obstacles.yaml)", false,
            "FILE")
      .list("--overrides", args.run.override_files,
            "YAML file of run sections merged over the config files (repeatable: merged in order)")
      .flag("--paths", args.paths,
            "also OUT/<policy>/<stem>_paths.yaml: each episode's actions, head path (10 Hz), start, goal and obstacles");
  cli.parse(argc, argv);
  args.evaluation.seed = static_cast<std::uint64_t>(seed);
  if (args.policies.empty())
    args.policies = { "checkpoint", "heuristic" };
  if (args.stem.empty())
    args.stem = args.run.terrain;
  if (args.checkpoints.empty())
    args.checkpoints = { std::string(SNAKE_DDQN_MODELS_DIR) + "/best.pt" };
  return args;
}
/// Records the episodes' head paths from the task's physics steps (every kEvery-th, and each episode's first).
class PathRecorder
{
public:
  static constexpr int kEvery = 12;  ///< physics steps between two points: 10 Hz at 120 Hz physics

  explicit PathRecorder(snake_ddqn::SnakeTask& task) : task_(task)
  {
    task_.setPhysicsStepObserver([this](const snake_ddqn::SnakeWorld& world) {
      if (!episode_ || steps_++ % kEvery == 0)
        point(world);
    });
  }
  ~PathRecorder() { task_.setPhysicsStepObserver({}); }

  /// Closes the episode just run (its outcome) and starts the next.
  void endEpisode(const snake_ddqn::EpisodeOutcome& outcome)
  {
    if (!episode_)
      return;
    point(task_.simulator().world());
    (*episode_)["episode"] = outcome.episode;
    (*episode_)["reached_goal"] = outcome.reached_goal;
    (*episode_)["steps"] = outcome.steps;
    (*episode_)["collision_steps"] = outcome.collision_steps;
    (*episode_)["actions"] = outcome.actions;
    (*episode_)["actions"].SetStyle(YAML::EmitterStyle::Flow);
    episodes_.push_back(*episode_);
    episode_.reset();
  }

  void write(const std::string& path) const
  {
    YAML::Node root;
    root["episodes"] = episodes_;
    std::ofstream out(path);
    out << root << "\n";
    if (!out)
      throw std::runtime_error(path + ": cannot be written");
  }

private:
  void point(const snake_ddqn::SnakeWorld& world)
  {
    if (!episode_)
    {
      // The first physics step of an episode: its goal and obstacles (their paths hold them at any time).
      episode_ = YAML::Node(YAML::NodeType::Map);
      (*episode_)["goal"] = std::vector<double>{ task_.goalX(), task_.goalY() };
      (*episode_)["goal_radius"] = task_.config().goal_radius;
      (*episode_)["obstacles"] = YAML::Node(YAML::NodeType::Sequence);
      for (const snake_ddqn::Obstacle& o : world.obstacles())
        (*episode_)["obstacles"].push_back(snake_ddqn::obstacleToYaml(o));
      (*episode_)["path"] = YAML::Node(YAML::NodeType::Sequence);
      steps_ = 1;
    }
    YAML::Node p(YAML::NodeType::Sequence);
    p.push_back(world.time());
    p.push_back(world.headX());
    p.push_back(world.headY());
    p.SetStyle(YAML::EmitterStyle::Flow);
    (*episode_)["path"].push_back(p);
  }

  snake_ddqn::SnakeTask& task_;
  std::optional<YAML::Node> episode_;
  YAML::Node episodes_{ YAML::NodeType::Sequence };
  long long steps_ = 0;
};
}  // namespace

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  const Args args = parseArgs(argc, argv);
  installStopSignalHandlers();
  std::unique_ptr<SnakeTask> task;
  std::vector<std::unique_ptr<Policy>> policies;
  EvaluationConfig evaluation = args.evaluation;
  try
  {
    const RunConfig run = loadRunConfig(args.run);
    requireFixedTerrain(run, "snake_evaluate");
    evaluation.max_episode_steps = run.training.max_episode_steps;
    task = makeTask(run);
    installGoalDetector(run, { task.get() });
    for (const std::string& name : args.policies)
    {
      if (name == "checkpoint")
      {
        auto greedy =
            std::make_unique<GreedyPolicy>(
            loadGreedyPolicy(args.checkpoints, task->encoder(), task->actionCount(), task->sensingRecord()));
        for (const CheckpointInfo& member : greedy->members())
        {
          const std::string warning = physicsMismatchWarning(member, run);
          if (!warning.empty())
            std::cerr << "snake_evaluate: warning: " << warning << std::endl;
        }
        policies.push_back(std::move(greedy));
      }
      else
        policies.push_back(
            makeBaselinePolicy(name, task->actionCount(), args.heuristic_threshold_deg, run.task.goal_sensing));
    }
    checkEvaluationOutputDir(args.out);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_evaluate: " << e.what() << std::endl;
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_evaluate: error: " << e.what() << std::endl;
    return kExitRuntimeFailure;
  }
  try
  {
    for (std::size_t p = 0; p < policies.size() && !stopSignalReceived(); ++p)
    {
      Evaluator evaluator(*task, *policies[p], evaluation);
      std::optional<PathRecorder> recorder;
      if (args.paths)
        recorder.emplace(*task);
      const std::vector<EpisodeOutcome> outcomes = evaluator.run(
          [&recorder](const EpisodeOutcome& outcome) {
            if (recorder)
              recorder->endEpisode(outcome);
          },
          stopSignalReceived);
      const EvaluationSummary summary = summarize(outcomes);
      writeEvaluationCsv(args.out + "/" + args.policies[p], args.stem, args.run.terrain, args.policies[p], outcomes,
                         summary);
      if (recorder)
        recorder->write(args.out + "/" + args.policies[p] + "/" + args.stem + "_paths.yaml");
      std::printf("%s %s: %d/%d reached, mean steps %.2f, collision steps %.2f per episode, mean reward %.2f\n",
                  args.stem.c_str(), args.policies[p].c_str(), summary.successes, summary.episodes,
                  summary.mean_steps, summary.mean_collision_steps, summary.mean_reward);
      std::fflush(stdout);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_evaluate: error: " << e.what() << std::endl;
    return kExitRuntimeFailure;
  }
  return kExitSuccess;
}
