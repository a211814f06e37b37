// terrain_sweep: evaluates policies on a grid of terrains (config/sweep.yaml), 50 episodes per cell, the same
// starts and goals for every policy and cell, on every core. Writes <out>/sweep.csv and the values in effect
// (<out>/sweep_config.yaml); scripts/terrain_sweep.sh adds the table and the heat maps.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "package_config_dir.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/common/atomic_file.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/terrain/terrain_sweep.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace
{
using namespace snake_ddqn;

struct Args
{
  RunSources run;
  std::string sweep_file;
  std::string checkpoint;
  std::vector<std::string> policies;
  double heuristic_threshold_deg = HeuristicPolicy::kDefaultThresholdDeg;
  long long episodes = 0;  ///< 0: as in the sweep file
  long long threads = 0;   ///< 0: every core
  std::string out;
};

Args parseArgs(int argc, char** argv)
{
  Args args;
  args.run.config_dir = packageConfigDir(SNAKE_DDQN_SOURCE_DIR "/config");
  args.run.terrain = "";
  CommandLine cli("terrain_sweep",
                  "  policies: checkpoint (greedy, --checkpoint), heuristic, random; default checkpoint and heuristic\n"
                  "  exit status: 0 done, 2 bad arguments or configuration, 1 any other error");
  cli.text("--out", args.out, "output directory: sweep.csv, sweep_config.yaml", true, "DIR")
      .text("--sweep", args.sweep_file, "sweep file (default config/sweep.yaml)", false, "FILE")
      .text("--checkpoint", args.checkpoint, "the learned policy: a policy file or a training checkpoint (default models/best.pt)", false, "FILE")
      .list("--policy", args.policies, "a policy to evaluate (repeatable)")
      .number("--heuristic-threshold-deg", args.heuristic_threshold_deg, 0.0, 180.0, "dead band of the heuristic [deg]")
      .integer("--episodes", args.episodes, 1, 1000000, "episodes per cell and policy (default: the sweep file's)")
      .integer("--threads", args.threads, 1, 256, "worker threads (default: every core)")
      .text("--model", args.run.model, kModelOptionHelp, false, "NAME|FILE")
      .text("--terrains", args.run.terrains_file, "terrains file holding the base terrain", false, "FILE")
      .text("--config", args.run.config_dir, "config directory", false, "DIR")
      .list("--overrides", args.run.override_files,
            "YAML file of run sections merged over the config files, e.g. task: {observation: history} for a "
            "policy trained on it (repeatable)");
  cli.parse(argc, argv);
  if (args.sweep_file.empty())
    args.sweep_file = args.run.config_dir + "/sweep.yaml";
  if (args.checkpoint.empty())
    args.checkpoint = std::filesystem::path(args.run.config_dir).parent_path().string() + "/models/best.pt";
  if (args.policies.empty())
    args.policies = { "checkpoint", "heuristic" };
  return args;
}

/// The policies by name; the checkpoint's greedy policy is loaded once and shared (its act() is const).
std::vector<SweepPolicy> makePolicies(const Args& args, int action_count, const RunConfig& run)
{
  std::vector<SweepPolicy> policies;
  std::shared_ptr<const GreedyPolicy> greedy;
  for (const std::string& name : args.policies)
  {
    for (const SweepPolicy& earlier : policies)
      if (earlier.name == name)
        throw ConfigError("--policy '" + name + "' is given twice");
    if (name == "checkpoint")
    {
      greedy = std::make_shared<const GreedyPolicy>(
          loadGreedyPolicy(args.checkpoint, observationEncoder(run.task), action_count,
                           sensingRecordOf(run.task.goal_sensing)));  // the sweep's tasks have no camera
      const std::string warning = physicsMismatchWarning(greedy->info(), run);
      if (!warning.empty())
        std::cerr << "terrain_sweep: warning: " << warning << std::endl;
      policies.push_back({ name, [greedy] {
                            return std::make_unique<FunctionPolicy>(
                                "checkpoint", [greedy](const Observation& o, const EnvironmentInfo&) {
                                  return greedy->act(o);
                                });
                          } });
    }
    else
    {
      const GoalSensing sensing = run.task.goal_sensing;
      makeBaselinePolicy(name, action_count, args.heuristic_threshold_deg, sensing);  // an unknown name fails here
      const double threshold = args.heuristic_threshold_deg;
      policies.push_back({ name, [name, action_count, threshold, sensing] {
                            return makeBaselinePolicy(name, action_count, threshold, sensing);
                          } });
    }
  }
  return policies;
}
}  // namespace

int main(int argc, char** argv)
{
  const Args args = parseArgs(argc, argv);
  try
  {
    const RunConfig run = loadRunConfig(args.run);
    requireFixedTerrain(run, "terrain_sweep");
    if (run.obstacle_layout)
      throw ConfigError("terrain_sweep: task: key 'obstacles': value '" + run.task.obstacles +
                        "' is invalid: expected none (the sweep measures the obstacle-free task)");
    SweepConfig sweep = loadSweepConfig(args.sweep_file);
    if (args.episodes > 0)
      sweep.episodes = static_cast<int>(args.episodes);
    const TerrainConfig& base = run.terrains.get(sweep.base_terrain);
    const std::vector<SweepCell> cells = sweepCells(sweep, base);
    const std::vector<SweepPolicy> policies = makePolicies(args, kGaitCount, run);
    std::filesystem::create_directories(args.out);
    const int threads =
        args.threads > 0 ? static_cast<int>(args.threads) : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::cerr << "terrain_sweep: " << cells.size() << " cells x " << policies.size() << " policies x "
              << sweep.episodes << " episodes on " << threads << " threads\n";

    const std::vector<SweepResult> results = runSweep(sweep, cells, policies, run.task, run.snake, run.gaits,
                                                      run.training.max_episode_steps, threads);
    std::ostringstream csv;
    csv << sweepCsvHeader(sweep) << '\n';
    for (const SweepResult& r : results)
      csv << sweepCsvRow(cells[static_cast<std::size_t>(r.cell)], r) << '\n';
    writeFileAtomically(args.out + "/sweep.csv", csv.str());

    YAML::Node effective = sweepConfigToYaml(sweep);
    effective["base_terrain_definition"] = terrainToYaml(base);
    effective["checkpoint"] = args.checkpoint;
    effective["heuristic_threshold_deg"] = args.heuristic_threshold_deg;
    effective["run"] = run.effective();
    YAML::Emitter out;
    out << effective;
    writeFileAtomically(args.out + "/sweep_config.yaml", std::string(out.c_str()) + "\n");
    std::cerr << "terrain_sweep: wrote " << args.out << "/sweep.csv\n";
  }
  catch (const ConfigError& e)
  {
    std::cerr << "terrain_sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "terrain_sweep: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
  return kExitSuccess;
}
