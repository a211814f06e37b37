// snake_train: the training of train_node without ROS (the same SnakeTask, Trainer and config files), for
// crash tests, soak runs and machines without a master. SIGINT or SIGTERM stops after the current step and
// writes latest.pt, like train_node.
#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "snake_ddqn/rl/agent_config.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/snake_task.h"
#include "snake_ddqn/common/stop_signal.h"
#include "snake_ddqn/sim/terrain.h"
#include "snake_ddqn/agent/trainer.h"

namespace
{
const char* const kUsage =
    "usage: snake_train --output-dir DIR [--resume] [--terrain NAME] [--config-dir DIR] [--overrides FILE]\n"
    "                   [--report-every N]\n"
    "  Trains on TERRAIN (default mud) with DIR/{snake,gaits,task,ddqn,terrains}.yaml of --config-dir (default\n"
    "  the package's config/); --overrides is a YAML file of sections snake, gaits, task, agent, training\n"
    "  merged over them. --resume continues from DIR/latest.pt; without it a DIR holding a run is refused.\n"
    "  --report-every N prints resident memory and open file descriptors every N episodes.\n"
    "  exit status: 0 done or stopped by SIGINT/SIGTERM, 2 bad arguments or configuration, 1 runtime error\n"
    "  (learning diverged, a checkpoint or log could not be written)";

struct Args
{
  std::string output_dir;
  std::string config_dir = SNAKE_DDQN_CONFIG_DIR;
  std::string terrain = "mud";
  std::string overrides;
  bool resume = false;
  long long report_every = 0;
};

[[noreturn]] void usageError(const std::string& message)
{
  std::cerr << "snake_train: " << message << "\n" << kUsage << std::endl;
  std::exit(2);
}

Args parseArgs(int argc, char** argv)
{
  Args args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help")
    {
      std::cout << kUsage << std::endl;
      std::exit(0);
    }
    if (flag == "--resume")
    {
      args.resume = true;
      continue;
    }
    if (i + 1 >= argc)
      usageError(flag + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--output-dir")
      args.output_dir = value;
    else if (flag == "--config-dir")
      args.config_dir = value;
    else if (flag == "--terrain")
      args.terrain = value;
    else if (flag == "--overrides")
      args.overrides = value;
    else if (flag == "--report-every")
    {
      char* end = nullptr;
      args.report_every = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || args.report_every < 1)
        usageError("--report-every '" + value + "': expected an integer >= 1");
    }
    else
      usageError("unknown argument '" + flag + "'");
  }
  if (args.output_dir.empty())
    usageError("--output-dir is required");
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

/// The value of `key` in the overrides mapping, or an undefined node.
YAML::Node overrideOf(const YAML::Node& overrides, const std::string& key)
{
  if (overrides.IsMap())
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
      if (it->first.Scalar() == key)
        return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

/// `section` of the overrides merged over the file `name` of the config directory.
YAML::Node section(const Args& args, const YAML::Node& overrides, const std::string& section, const std::string& name,
                   std::string& source)
{
  source = args.config_dir + "/" + name;
  const YAML::Node over = overrideOf(overrides, section);
  if (over.IsDefined())
    source += " with " + args.overrides + ": " + section + " over it";
  return snake_ddqn::mergeYaml(snake_ddqn::loadYamlFile(args.config_dir + "/" + name), over);
}
}  // namespace

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  const Args args = parseArgs(argc, argv);
  installStopSignalHandlers();

  std::unique_ptr<SnakeTask> task;
  std::unique_ptr<Trainer> trainer;
  try
  {
    YAML::Node overrides;
    if (!args.overrides.empty())
    {
      overrides = loadYamlFile(args.overrides);
      ConfigReader known(overrides, args.overrides);
      for (const char* key : { "snake", "gaits", "task", "agent", "training" })
        known.child(key);
      known.finish();
    }
    std::string source;
    const SnakeConfig snake = snakeConfigFromYaml(section(args, overrides, "snake", "snake.yaml", source), source);
    const GaitConfig gaits = gaitConfigFromYaml(section(args, overrides, "gaits", "gaits.yaml", source), source);
    const TaskConfig task_config = taskConfigFromYaml(section(args, overrides, "task", "task.yaml", source), source);
    YAML::Node ddqn_over(YAML::NodeType::Map);
    for (const char* key : { "agent", "training" })
      if (overrideOf(overrides, key).IsDefined())
        ddqn_over[key] = overrideOf(overrides, key);
    AgentConfig agent;
    TrainingConfig training;
    const std::string ddqn_path = args.config_dir + "/ddqn.yaml";
    ddqnConfigFromYaml(mergeYaml(loadYamlFile(ddqn_path), ddqn_over),
                       ddqn_path + (args.overrides.empty() ? "" : " with " + args.overrides + " over it"), agent,
                       training);
    training.output_dir = args.output_dir;
    const TerrainConfig terrain = TerrainLibrary::load(args.config_dir + "/terrains.yaml").get(args.terrain);

    task = std::make_unique<SnakeTask>(task_config, snake, gaits, terrain);
    trainer = std::make_unique<Trainer>(agent, training, *task);
    if (args.resume)
    {
      trainer->resume(args.output_dir + "/latest.pt");
      std::printf("resumed episode %d total_steps %lld gradient_steps %lld epsilon %.17g best_reward %.17g "
                  "failed_episodes %d\n",
                  trainer->episode(), trainer->totalSteps(), trainer->gradientSteps(), trainer->epsilon(),
                  trainer->bestReward(), trainer->failedEpisodes());
    }
    const OutputDirReport report = trainer->openOutputDir();
    for (const auto& name : report.removed_temporaries)
      std::printf("removed %s\n", name.c_str());
    if (report.episode_rows_dropped || report.step_rows_dropped)
      std::printf("dropped %d episode rows and %lld step rows written after the checkpoint\n",
                  report.episode_rows_dropped, report.step_rows_dropped);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "snake_train: " << e.what() << std::endl;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_train: error: " << e.what() << std::endl;
    return 1;
  }

  trainer->setEpisodeCallback([&args](const EpisodeRecord& r) {
    std::printf("episode %d steps %lld epsilon %.17g reward %.6g%s%s\n", r.episode, r.total_steps, r.epsilon,
                r.reward, r.failed ? " FAILED" : "", r.new_best ? " best" : "");
    if (args.report_every > 0 && r.episode % args.report_every == 0)
      std::printf("resources episode %d steps %lld rss_kb %lld fds %d\n", r.episode, r.total_steps, residentKb(),
                  openFds());
    std::fflush(stdout);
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
    return 1;
  }
  return 0;
}
