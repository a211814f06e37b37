// The package's config/ for the ROS-free tools, without ROS: an installed tool finds it beside itself.
#ifndef SNAKE_DDQN_TOOLS_PACKAGE_CONFIG_DIR_H
#define SNAKE_DDQN_TOOLS_PACKAGE_CONFIG_DIR_H

#include <filesystem>
#include <string>
#include <system_error>

namespace snake_ddqn
{
/// <prefix>/share/snake_ddqn/config when this executable is <prefix>/lib/snake_ddqn/<tool> of an install space
/// (catkin's layout), else `built_in`, the config/ of the source tree it was built from (devel space).
inline std::string packageConfigDir(const std::string& built_in)
{
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    return built_in;
  const std::filesystem::path installed = exe.parent_path().parent_path().parent_path() / "share/snake_ddqn/config";
  return std::filesystem::is_directory(installed, error) ? installed.string() : built_in;
}
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TOOLS_PACKAGE_CONFIG_DIR_H
