// snake_train: the training of train_node without ROS (the same SnakeTask, Trainer and config files), for
// crash tests, soak runs and machines without a master. SIGINT or SIGTERM stops after the current step and
// writes latest.pt, like train_node.
#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/agent/trainer.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/common/stop_signal.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace
{
struct Args
{
  snake_ddqn::RunSources run;
  std::string output_dir;
  bool resume = false;
  std::string init_weights;  ///< "" = the config's training.init_weights
  long long report_every = 0;
};

Args parseArgs(int argc, char** argv)
{
  Args args;
  args.run.config_dir = SNAKE_DDQN_CONFIG_DIR;
  snake_ddqn::CommandLine cli(
      "snake_train",
      "  Trains on TERRAIN with DIR/{snake,gaits,task,ddqn,terrains}.yaml of --config-dir (default the package's\n"
      "  config/); --overrides is a YAML file of sections snake, gaits, task, agent, training, terrains,\n"
      "  terrain_randomisation merged over them in order (config/randomised.yaml: terrain randomisation).\n"
      "  --resume continues from DIR/latest.pt; without it a DIR holding a run is refused. --init-weights starts\n"
      "  a new run from another run's or a policy file's weights (training.init_weights).\n"
      "  exit status: 0 done or stopped by SIGINT/SIGTERM, 2 bad arguments or configuration, 1 runtime error\n"
      "  (learning diverged, a checkpoint or log could not be written)");
  cli.text("--output-dir", args.output_dir, "run directory: best.pt, latest.pt, episodes.csv, steps.csv, run_config.yaml",
           true, "DIR")
      .flag("--resume", args.resume, "continue from DIR/latest.pt")
      .text("--init-weights", args.init_weights, "checkpoint or policy file whose weights start the run", false, "FILE")
      .text("--terrain", args.run.terrain, "terrain name in terrains.yaml (default " + args.run.terrain + ")", false, "NAME")
      .text("--model", args.run.model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .text("--config-dir", args.run.config_dir, "directory of the config files", false, "DIR")
      .list("--overrides", args.run.override_files, "YAML file of sections merged over the config files (repeatable: "
                                                    "merged in order)")
      .integer("--report-every", args.report_every, 1, std::numeric_limits<long long>::max(),
               "print resident memory and open file descriptors every N episodes");
  cli.parse(argc, argv);
  return args;
}

/// VmRSS of this process [kB], from /proc/self/status.
long long residentKb()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0)
      return std::atoll(line.c_str() + 6);
  return -1;
}

/// Open file descriptors of this process (entries of /proc/self/fd, less the one reading it).
int openFds()
{
  DIR* dir = opendir("/proc/self/fd");
  if (!dir)
    return -1;
  int count = 0;
  while (const dirent* entry = readdir(dir))
    if (entry->d_name[0] != '.')
      ++count;
  closedir(dir);
  return count - 1;
}

}  // namespace

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  const Args args = parseArgs(argc, argv);
  installStopSignalHandlers();

  std::unique_ptr<SnakeTask> task, validation_task;
  std::unique_ptr<Trainer> trainer;
  try
  {
    RunConfig run = loadRunConfig(args.run);
    run.training.output_dir = args.output_dir;
    if (!args.init_weights.empty())
      run.training.init_weights = args.init_weights;
    task = makeTrainingTask(run);
    validation_task = makeValidationTask(run);
    installGoalDetector(run, { task.get(), validation_task.get() });
    trainer = std::make_unique<Trainer>(run.agent, run.training, *task, validation_task.get());
    if (args.resume)
    {
      trainer->resume(args.output_dir + "/latest.pt");
      std::printf("resumed episode %d total_steps %lld gradient_steps %lld epsilon %.17g best_reward %.17g "
                  "failed_episodes %d\n",
                  trainer->episode(), trainer->totalSteps(), trainer->gradientSteps(), trainer->epsilon(),
                  trainer->bestReward(), trainer->failedEpisodes());
    }
    trainer->setRunConfig(run.describe());
    const OutputDirReport report = trainer->openOutputDir();
    for (const auto& name : report.removed_temporaries)
      std::printf("removed %s\n", name.c_str());
    if (report.episode_rows_dropped || report.step_rows_dropped || report.validation_rows_dropped)
      std::printf("dropped %d episode rows, %lld step rows and %d validation rows written after the checkpoint\n",
                  report.episode_rows_dropped, report.step_rows_dropped, report.validation_rows_dropped);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_train: " << e.what() << std::endl;
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_train: error: " << e.what() << std::endl;
    return kExitRuntimeFailure;
  }

  trainer->setEpisodeCallback([&args](const EpisodeRecord& r) {
    std::printf("episode %d steps %lld epsilon %.17g reward %.6g%s%s\n", r.episode, r.total_steps, r.epsilon,
                r.reward, r.failed ? " FAILED" : "", r.new_best ? " best" : "");
    if (args.report_every > 0 && r.episode % args.report_every == 0)
      std::printf("resources episode %d steps %lld rss_kb %lld fds %d\n", r.episode, r.total_steps, residentKb(),
                  openFds());
    std::fflush(stdout);
  });
  trainer->setValidationCallback([](const ValidationRecord& v) {
    std::printf("validation episode %d successes %d/%d mean_reward %.6g mean_steps %.4g%s\n", v.episode,
                v.successes, v.episodes, v.mean_reward, v.mean_steps, v.new_best ? " best" : "");
  });
  try
  {
    std::fflush(stdout);
    const StopReason reason = trainer->run(stopSignalReceived);
    std::printf("%s after %d episodes (%d failed) and %lld steps; best reward %.6g; latest.pt in %s\n",
                reason == StopReason::REQUESTED ? "stopped on request" : "finished", trainer->episode(),
                trainer->failedEpisodes(), trainer->totalSteps(), trainer->bestReward(), args.output_dir.c_str());
    if (args.report_every > 0)
      std::printf("resources end steps %lld rss_kb %lld fds %d\n", trainer->totalSteps(), residentKb(), openFds());
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_train: " << e.what() << std::endl;
    return kExitRuntimeFailure;
  }
  return kExitSuccess;
}
