// snake_evaluate: evaluate_node's evaluation without ROS (the same run config, task, policies, Evaluator and
// CSV files), for scripts that run many evaluations side by side and for machines without a master.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/common/stop_signal.h"
#include "snake_ddqn/rl/evaluator.h"
#include "snake_ddqn/rl/run_config.h"
#include "snake_ddqn/rl/snake_task.h"

namespace
{
struct Args
{
  snake_ddqn::RunSources run;
  std::string out;
  std::string stem;
  std::vector<std::string> policies;
  std::string checkpoint;
  double heuristic_threshold_deg = snake_ddqn::HeuristicPolicy::kDefaultThresholdDeg;
  snake_ddqn::EvaluationConfig evaluation;
};

Args parseArgs(int argc, char** argv)
{
  Args args;
  args.run.config_dir = SNAKE_DDQN_CONFIG_DIR;
  args.checkpoint = std::string(SNAKE_DDQN_MODELS_DIR) + "/best.pt";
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
      .text("--checkpoint", args.checkpoint, "the learned policy (default models/best.pt)", false, "FILE")
      .number("--heuristic-threshold-deg", args.heuristic_threshold_deg, 0.0, 180.0,
              "dead band of the heuristic and the avoider [deg]")
      .integer("--episodes", args.evaluation.episodes, 1, 1000000, "episodes per policy (default 50)")
      .integer("--seed", seed, 0, std::numeric_limits<long long>::max(), "evaluation seed (default 2021)")
      .text("--model", args.run.model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .text("--config-dir", args.run.config_dir, "directory of the config files", false, "DIR")
      .text("--obstacles-file", args.run.obstacles_file, "obstacle layouts (default config/obstacles.yaml)", false,
            "FILE")
      .list("--overrides", args.run.override_files,
            "YAML file of run sections merged over the config files (repeatable: merged in order)");
  cli.parse(argc, argv);
  args.evaluation.seed = static_cast<std::uint64_t>(seed);
  if (args.policies.empty())
    args.policies = { "checkpoint", "heuristic" };
  if (args.stem.empty())
    args.stem = args.run.terrain;
  return args;
}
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
    for (const std::string& name : args.policies)
    {
      if (name == "checkpoint")
        policies.push_back(
            std::make_unique<GreedyPolicy>(loadGreedyPolicy(args.checkpoint, task->encoder(), task->actionCount())));
      else
        policies.push_back(makeBaselinePolicy(name, task->actionCount(), args.heuristic_threshold_deg));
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
      const std::vector<EpisodeOutcome> outcomes = evaluator.run({}, stopSignalReceived);
      const EvaluationSummary summary = summarize(outcomes);
      writeEvaluationCsv(args.out + "/" + args.policies[p], args.stem, args.run.terrain, args.policies[p], outcomes,
                         summary);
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
