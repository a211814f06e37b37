// snake_urdf: prints the URDF of the snake of a run's configuration (launch files load it as
// robot_description for robot_state_publisher and RViz).
#include <iostream>
#include <string>
#include <vector>

#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/ros/snake_urdf.h"

int main(int argc, char** argv)
{
  std::string config_dir;
  std::string base_frame = "base_link";
  std::string model;
  std::vector<std::string> override_files;
  snake_ddqn::CommandLine cli("snake_urdf", "Prints the URDF of the snake of <config-dir>/snake.yaml with the physics "
                                            "model and the snake sections of the --overrides files merged over it, its "
                                            "camera's optical frame at the mount of camera.yaml and their camera sections (the body a node of "
                                            "the same files simulates). Exit status 0, or 2 for bad input.");
  cli.text("--config-dir", config_dir, "the run's config directory (snake.yaml)", true, "DIR")
      .text("--base-frame", base_frame, "frame of the head link; its prefix up to the last '/' prefixes the others",
            false, "NAME")
      .text("--model", model, snake_ddqn::kModelOptionHelp, false, "NAME|FILE")
      .list("--overrides", override_files, "a YAML file whose 'snake' and 'camera' sections (if any) override "
                                           "snake.yaml and camera.yaml; repeatable, later files win; other sections are ignored");
  cli.parse(argc, argv);
  try
  {
    snake_ddqn::RunSources sources;
    sources.config_dir = config_dir;
    sources.terrain = "";
    sources.model = model;
    YAML::Node snake(YAML::NodeType::Map), camera(YAML::NodeType::Map);
    for (const std::string& file : override_files)
    {
      const YAML::Node root = snake_ddqn::loadYamlFile(file);
      const YAML::Node section = snake_ddqn::yamlMember(root, "snake");
      if (section.IsDefined())
        snake = snake_ddqn::mergeYaml(snake, section);
      const YAML::Node camera_section = snake_ddqn::yamlMember(root, "camera");
      if (camera_section.IsDefined())
        camera = snake_ddqn::mergeYaml(camera, camera_section);
    }
    sources.overrides = YAML::Node(YAML::NodeType::Map);
    sources.overrides["snake"] = snake;
    sources.overrides["camera"] = camera;
    sources.overrides_source = "the snake and camera sections of --overrides";
    const snake_ddqn::RunConfig run = snake_ddqn::loadRunConfig(sources);
    std::cout << snake_ddqn::snakeUrdf(run.snake, base_frame, run.camera.mount);
  }
  catch (const snake_ddqn::ConfigError& e)
  {
    std::cerr << "snake_urdf: " << e.what() << '\n';
    return snake_ddqn::kExitBadInput;
  }
  return snake_ddqn::kExitSuccess;
}
