#include "snake_ddqn/common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace snake_ddqn
{
namespace
{
std::string errnoText()
{
  return std::strerror(errno);
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty())
    dir = ".";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(path + ": cannot create the directory " + dir.string() + ": " + ec.message());
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(path + ": cannot create the temporary file " + tmp + ": " + errnoText());
  std::size_t written = 0;
  while (written < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
    {
      const std::string why = errnoText();
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(path + ": writing " + tmp + " failed: " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
  {
    const std::string why = errnoText();
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": flushing " + tmp + " failed: " + why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string why = errnoText();
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": renaming " + tmp + " failed: " + why);
  }
  // Make the rename itself durable.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0)
  {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace snake_ddqn
