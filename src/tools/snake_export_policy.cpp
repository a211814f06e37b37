// snake_export_policy: the policy file of a training checkpoint (policy_file.h): the online network and what
// it needs to act, without the replay memory and the optimiser's state. models/*.pt are its output.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "package_config_dir.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace
{
struct Args
{
  snake_ddqn::RunSources run;
  std::string checkpoint;
  std::string output;
  std::string note;
  bool config_given = false;  ///< any of the training's config flags
};

Args parseArgs(int argc, char** argv)
{
  Args args;
  args.run.config_dir = snake_ddqn::packageConfigDir(SNAKE_DDQN_CONFIG_DIR);
  snake_ddqn::CommandLine cli(
      "snake_export_policy",
      "  Writes the policy file of a training checkpoint: its online network, its training state and the run\n"
      "  config in effect (observation, physics model), a few MB; evaluate_node, snake_evaluate and terrain_sweep\n"
      "  load it as they load a checkpoint, and Trainer::resume refuses it. The run config is the run's\n"
      "  run_config.yaml beside the checkpoint, or, given any of --config-dir, --terrain, --model, --overrides,\n"
      "  rebuilt from the same flags as the training's snake_train (for runs that predate run_config.yaml).\n"
      "  exit status: 0 written, 2 bad arguments, configuration or checkpoint, 1 the file could not be written");
  cli.text("--checkpoint", args.checkpoint, "the training checkpoint (a run's best.pt or latest.pt)", true, "FILE")
      .text("--output", args.output, "the policy file to write, e.g. models/best.pt", true, "FILE")
      .text("--terrain", args.run.terrain, "the training's terrain (default " + args.run.terrain + ")", false, "NAME")
      .text("--model", args.run.model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .text("--config-dir", args.run.config_dir, "directory of the config files", false, "DIR")
      .list("--overrides", args.run.override_files, "the training's YAML file of run sections (repeatable: merged "
                                                    "in order)")
      .text("--note", args.note, "provenance, e.g. \"run.sh at 4fd832c, seed 1\"", false, "TEXT");
  cli.parse(argc, argv);
  for (const char* flag : { "--terrain", "--model", "--config-dir", "--overrides" })
    args.config_given = args.config_given || cli.given(flag);
  return args;
}

std::string readText(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  const Args args = parseArgs(argc, argv);
  PolicyExport e;
  e.checkpoint = args.checkpoint;
  e.output = args.output;
  e.note = args.note;
  std::error_code ec;
  if (std::filesystem::equivalent(args.output, args.checkpoint, ec))
  {
    std::cerr << "snake_export_policy: --output '" << args.output
              << "': is the checkpoint itself: expected another file (the training keeps its checkpoint)" << std::endl;
    return kExitBadInput;
  }
  try
  {
    if (args.config_given)
    {
      const RunConfig run = loadRunConfig(args.run);
      e.run_config_yaml = run.describe();
      e.observation = observationEncoder(run.task)->name();
      e.physics_model = physicsModelName(run);
    }
    else
    {
      const std::string file = (std::filesystem::path(args.checkpoint).parent_path() / "run_config.yaml").string();
      if (!std::filesystem::is_regular_file(file, ec))
        throw ConfigError("--checkpoint '" + args.checkpoint + "': no run_config.yaml beside it (a run that predates "
                          "it): give the training's config flags (--terrain, --model, --overrides)");
      e.run_config_yaml = readText(file);
      const YAML::Node node = YAML::Load(e.run_config_yaml);
      RunConfig recorded;
      recorded.config_dir = node["config_dir"] ? node["config_dir"].as<std::string>() : "";
      recorded.model_file = node["model_file"] ? node["model_file"].as<std::string>() : "";
      e.physics_model = physicsModelName(recorded);
    }
    const CheckpointInfo written = exportPolicy(e);
    std::printf("wrote %s: %s, episode %d, observation %s, physics model %s\n", args.output.c_str(),
                written.shape.describe().c_str(), written.episode, written.observation.c_str(),
                written.policy.physics_model.c_str());
  }
  catch (const YAML::Exception& ex)
  {
    std::cerr << "snake_export_policy: --checkpoint '" << args.checkpoint << "': its run_config.yaml: " << ex.what()
              << std::endl;
    return kExitBadInput;
  }
  catch (const CheckpointError& ex)
  {
    // A file that could not be written is the run's failure; everything else is the input's.
    const std::string what = ex.what();
    const bool unwritable = what.rfind(args.output + ":", 0) == 0 && what.rfind(args.checkpoint + ":", 0) != 0;
    std::cerr << "snake_export_policy: " << (unwritable ? "" : "--checkpoint: ") << ex.what() << std::endl;
    return unwritable ? kExitRuntimeFailure : kExitBadInput;
  }
  catch (const ConfigError& ex)
  {
    std::cerr << "snake_export_policy: " << ex.what() << std::endl;
    return kExitBadInput;
  }
  catch (const std::exception& ex)
  {
    std::cerr << "snake_export_policy: error: " << ex.what() << std::endl;
    return kExitRuntimeFailure;
  }
  return kExitSuccess;
}
