// The layers of the tree (docs/architecture.md): every header and source sits in a layer folder, includes
// only its own layer and the ones below it, ROS only in ros/, libtorch only in agent/; rl/navigation and
// rl/perception (the goal detectors' interface, the classical detector, the detectors' data sets and accuracy)
// include no other rl sub-folder; the learned detector's headers (agent/perception) are torch-free.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

// Lowest first; tools/ may use every layer but ros/.
const std::map<std::string, int> kLayerRank = { { "common", 0 }, { "sim", 1 }, { "rl", 2 }, { "agent", 3 }, { "ros", 4 } };
const int kToolsRank = 3;

struct SourceFile
{
  std::string path;   ///< relative to the source tree
  std::string layer;  ///< common | sim | rl | agent | ros | tools
};

std::vector<SourceFile> layeredFiles()
{
  const fs::path root = SNAKE_DDQN_SOURCE_DIR;
  std::vector<SourceFile> files;
  for (const char* top : { "include/snake_ddqn", "src" })
    for (const auto& entry : fs::recursive_directory_iterator(root / top))
    {
      if (!entry.is_regular_file())
        continue;
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp")
        continue;
      const fs::path relative = fs::relative(entry.path(), root / top);
      const std::string layer = relative.begin()->string();
      files.push_back({ (fs::path(top) / relative).string(), relative.has_parent_path() ? layer : "" });
    }
  return files;
}

std::vector<std::string> includes(const std::string& path)
{
  std::ifstream in(std::string(SNAKE_DDQN_SOURCE_DIR) + "/" + path);
  static const std::regex include_line(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<std::string> found;
  std::string line;
  std::smatch match;
  while (std::getline(in, line))
    if (std::regex_search(line, match, include_line))
      found.push_back(match[1]);
  return found;
}

bool isRosHeader(const std::string& header)
{
  static const std::regex ros(R"(^(ros/|XmlRpc|xmlrpcpp/|tf2|tf2_ros/|[a-z_]+_msgs/|rosgraph_msgs/|actionlib/))");
  return std::regex_search(header, ros);
}

bool isTorchHeader(const std::string& header)
{
  return header.rfind("torch/", 0) == 0 || header.rfind("ATen/", 0) == 0 || header.rfind("c10/", 0) == 0;
}

/// The rl/ sub-folder of a source file or an included header ("src/rl/task/x.cpp", "snake_ddqn/rl/task/x.h":
/// "task"), "" outside rl/.
std::string rlSubfolder(const std::string& path)
{
  static const std::regex rl(R"((^|/)rl/([a-z_]+)/)");
  std::smatch match;
  return std::regex_search(path, match, rl) ? std::string(match[2]) : std::string();
}

/// rl/navigation (the map and the planner) sits below the task: common/ and sim/, no other rl sub-folder.
bool navigationMayInclude(const std::string& header)
{
  const std::string subfolder = rlSubfolder(header);
  return subfolder.empty() || subfolder == "navigation";
}

/// rl/perception (GoalDetector and the classical detector) sits below the task too: common/ and sim/ only. A
/// learned detector implements GoalDetector in agent/, where libtorch may be included; ROS and libtorch stay out
/// of rl/ by the rules below.
bool perceptionMayInclude(const std::string& header)
{
  const std::string subfolder = rlSubfolder(header);
  return subfolder.empty() || subfolder == "perception";
}

/// The rl/ files of `subfolder` (at least `min_files` of them) include only what `may_include` allows.
void expectSubfolderIncludesOnly(const std::string& subfolder, bool (*may_include)(const std::string&), int min_files)
{
  int files = 0;
  for (const SourceFile& file : layeredFiles())
  {
    if (rlSubfolder(file.path) != subfolder)
      continue;
    ++files;
    for (const std::string& header : includes(file.path))
      EXPECT_TRUE(may_include(header)) << file.path << " (rl/" << subfolder << ") includes " << header;
  }
  EXPECT_GE(files, min_files);
}

TEST(Layers, EveryFileSitsInALayerFolder)
{
  const std::vector<SourceFile> files = layeredFiles();
  ASSERT_GT(files.size(), 40u);
  for (const SourceFile& file : files)
    EXPECT_TRUE(kLayerRank.count(file.layer) || file.layer == "tools") << file.path << " is outside the layer folders";
}

TEST(Layers, NoLayerIncludesAHigherOne)
{
  static const std::regex own_header(R"(^snake_ddqn/([a-z_]+)/)");
  for (const SourceFile& file : layeredFiles())
  {
    const int rank = file.layer == "tools" ? kToolsRank : kLayerRank.count(file.layer) ? kLayerRank.at(file.layer) : -1;
    for (const std::string& header : includes(file.path))
    {
      std::smatch match;
      if (!std::regex_search(header, match, own_header) || !kLayerRank.count(match[1]))
        continue;
      EXPECT_LE(kLayerRank.at(match[1]), rank) << file.path << " (" << file.layer << ") includes " << header;
    }
  }
}

/// Expects no file outside `allowed_layer` to include a header that `is_forbidden` recognises.
void expectOnlyIn(const std::string& allowed_layer, bool (*is_forbidden)(const std::string&), const std::string& what)
{
  for (const SourceFile& file : layeredFiles())
  {
    if (file.layer == allowed_layer)
      continue;
    for (const std::string& header : includes(file.path))
      EXPECT_FALSE(is_forbidden(header)) << file.path << " includes the " << what << " header " << header;
  }
}

TEST(Layers, RosOnlyInTheRosLayer)
{
  expectOnlyIn("ros", isRosHeader, "ROS");
}

TEST(Layers, TorchOnlyInTheAgentLayer)
{
  expectOnlyIn("agent", isTorchHeader, "libtorch");
}

TEST(Layers, NavigationIncludesNoOtherRlSubfolder)
{
  expectSubfolderIncludesOnly("navigation", navigationMayInclude, 6);  // three headers, three sources
}

TEST(Layers, PerceptionIncludesNoOtherRlSubfolder)
{
  expectSubfolderIncludesOnly("perception", perceptionMayInclude, 10);  // five headers, five sources
}

// The learned goal detector's headers (agent/perception) are torch-free (a pimpl): the detector node in ros/
// and the tools include them without parsing torch.h.
TEST(Layers, LearnedDetectorHeadersAreTorchFree)
{
  int headers = 0;
  for (const SourceFile& file : layeredFiles())
  {
    if (file.path.rfind("include/snake_ddqn/agent/perception/", 0) != 0)
      continue;
    ++headers;
    for (const std::string& header : includes(file.path))
      EXPECT_FALSE(isTorchHeader(header)) << file.path << " includes " << header;
  }
  EXPECT_GE(headers, 1);
}

// The checks above must be able to fail: a hand-made violation of each rule is recognised.
TEST(Layers, RulesRecogniseViolations)
{
  EXPECT_TRUE(isRosHeader("ros/ros.h"));
  EXPECT_TRUE(isRosHeader("sensor_msgs/LaserScan.h"));
  EXPECT_TRUE(isRosHeader("tf2_ros/transform_broadcaster.h"));
  EXPECT_FALSE(isRosHeader("snake_ddqn/ros/node_params.h"));
  EXPECT_FALSE(isRosHeader("yaml-cpp/yaml.h"));
  EXPECT_TRUE(isTorchHeader("torch/torch.h"));
  EXPECT_TRUE(isTorchHeader("ATen/CPUGeneratorImpl.h"));
  EXPECT_FALSE(isTorchHeader("snake_ddqn/agent/trainer.h"));
  EXPECT_EQ(rlSubfolder("src/rl/navigation/global_planner.cpp"), "navigation");
  EXPECT_EQ(rlSubfolder("include/snake_ddqn/rl/navigation/occupancy_grid.h"), "navigation");
  EXPECT_EQ(rlSubfolder("src/sim/snake_world.cpp"), "");
  EXPECT_FALSE(navigationMayInclude("snake_ddqn/rl/task/observation_builder.h"));
  EXPECT_FALSE(navigationMayInclude("snake_ddqn/rl/obstacles/obstacle_layouts.h"));
  EXPECT_FALSE(navigationMayInclude("snake_ddqn/rl/robot/pose_buffer.h"));
  EXPECT_TRUE(navigationMayInclude("snake_ddqn/rl/navigation/occupancy_grid.h"));
  EXPECT_TRUE(navigationMayInclude("snake_ddqn/sim/obstacle.h"));
  EXPECT_TRUE(navigationMayInclude("yaml-cpp/yaml.h"));
  EXPECT_EQ(rlSubfolder("src/rl/perception/colour_goal_detector.cpp"), "perception");
  EXPECT_FALSE(perceptionMayInclude("snake_ddqn/rl/task/snake_task.h"));
  EXPECT_FALSE(perceptionMayInclude("snake_ddqn/rl/navigation/occupancy_grid.h"));
  EXPECT_TRUE(perceptionMayInclude("snake_ddqn/rl/perception/goal_detector.h"));
  EXPECT_TRUE(perceptionMayInclude("snake_ddqn/sim/camera.h"));
  EXPECT_TRUE(perceptionMayInclude("snake_ddqn/common/config_fields.h"));
}

}  // namespace
