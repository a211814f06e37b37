#include "snake_ddqn/rl/training/run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "snake_ddqn/common/atomic_file.h"
#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
/// The files that make a directory "hold a run".
const char* const kRunFiles[] = { "latest.pt", "best.pt", "episodes.csv", "steps.csv", "validation.csv" };
}  // namespace

long long trimCsv(const std::string& path, double limit)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return 0;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t keep = 0;  // bytes kept
  long long dropped = 0;
  std::size_t pos = 0;
  bool header = true, cut = false;
  while (pos < text.size())
  {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
    {
      ++dropped;  // no newline: cut off by a kill
      break;
    }
    if (!header && !cut)
    {
      char* parsed_end = nullptr;
      const double first = std::strtod(text.c_str() + pos, &parsed_end);
      cut = parsed_end == text.c_str() + pos || *parsed_end != ',' || !(first <= limit);
    }
    if (header || !cut)
      keep = end + 1;
    else
      ++dropped;
    header = false;
    pos = end + 1;
  }
  if (dropped > 0)
    writeFileAtomically(path, text.substr(0, keep));
  return dropped;
}

RunDirectory::RunDirectory(std::string dir) : dir_(std::move(dir))
{
}

RunDirectory::~RunDirectory()
{
  if (lock_fd_ >= 0)
    ::close(lock_fd_);
}

std::string RunDirectory::path(const std::string& name) const
{
  return (std::filesystem::path(dir_) / name).string();
}

OutputDirReport RunDirectory::open(const ResumePoint* resume, bool step_log, const ProbeWriter& write_probe,
                                   bool validation_log)
{
  if (isOpen())
    return report_;
  const std::string where = "training: key 'output_dir': value '" + dir_ + "' is invalid: expected ";
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw ConfigError(where + "a directory that can be created (" + ec.message() + ")");
  if (lock_fd_ < 0)
  {
    const std::string lock_path = path(".lock");
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw ConfigError(where + "a writable directory (cannot create " + lock_path + ": " + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
    {
      ::close(fd);
      throw ConfigError(where + "a directory no other training process uses (another one holds " + lock_path + ")");
    }
    lock_fd_ = fd;
  }
  try
  {
    prepareLocked(resume, step_log, write_probe, validation_log);
  }
  catch (...)
  {
    ::close(lock_fd_);  // a refused directory is not kept locked
    lock_fd_ = -1;
    throw;
  }
  return report_;
}

void RunDirectory::prepareLocked(const ResumePoint* resume, bool step_log, const ProbeWriter& write_probe,
                                 bool validation_log)
{
  namespace fs = std::filesystem;
  const std::string where = "training: key 'output_dir': value '" + dir_ + "' is invalid: expected ";
  std::error_code ec;
  if (!resume)
  {
    std::string found;
    for (const char* name : kRunFiles)
      if (fs::exists(path(name)))
        found += (found.empty() ? "" : ", ") + std::string(name);
    if (!found.empty())
      throw ConfigError("training: key 'output_dir': '" + dir_ + "' already holds a run (" + found +
                        "): it is not overwritten. Resume it (train_node: ~resume true, launch argument "
                        "resume:=true) or choose another output_dir");
  }
  // Temporaries of a writer killed mid-checkpoint (we hold the lock: no live writer owns them).
  report_ = OutputDirReport();
  for (const auto& entry : fs::directory_iterator(dir_, ec))
  {
    const std::string name = entry.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos)
      report_.removed_temporaries.push_back(name);
  }
  for (const std::string& name : report_.removed_temporaries)
    fs::remove(path(name), ec);
  // A probe checkpoint of full size: an unwritable directory or a full disk fails now, not hours later.
  const std::string probe = path(".write_probe.pt");
  try
  {
    write_probe(probe);
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(where + "a directory with room for checkpoints: the probe write failed: " + e.what());
  }
  fs::remove(probe, ec);
  if (resume)
  {
    try
    {
      report_.episode_rows_dropped = static_cast<int>(trimCsv(path("episodes.csv"), resume->episode));
      report_.step_rows_dropped = trimCsv(path("steps.csv"), static_cast<double>(resume->total_steps));
      report_.validation_rows_dropped = static_cast<int>(trimCsv(path("validation.csv"), resume->episode));
    }
    catch (const std::runtime_error& e)
    {
      throw ConfigError(e.what());
    }
  }
  try
  {
    log_ = std::make_unique<TrainingLog>(dir_, step_log, validation_log);
  }
  catch (const std::runtime_error& e)
  {
    throw ConfigError(std::string("training: output_dir: ") + e.what());
  }
}

}  // namespace snake_ddqn
