// Runs the package's executables from a test: capture of stdout/stderr and the exit status, or a child left
// running to be signalled (kill -9 tests). POSIX only; no shell in between.
#ifndef SNAKE_DDQN_TEST_PROCESS_UTIL_H
#define SNAKE_DDQN_TEST_PROCESS_UTIL_H

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace snake_ddqn
{
namespace test
{
/// How a child process ended.
struct ProcessResult
{
  int exit_code = -1;   ///< exit status, or -1 when it died of a signal or timed out
  int signal = 0;       ///< the signal that ended it, 0 if it exited
  bool timed_out = false;
  std::string out;      ///< everything it wrote to stdout
  std::string err;      ///< everything it wrote to stderr
};

namespace detail
{
inline std::vector<char*> argvOf(const std::vector<std::string>& args)
{
  std::vector<char*> argv;
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

inline ProcessResult statusOf(int status)
{
  ProcessResult r;
  if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.signal = WTERMSIG(status);
  return r;
}
}  // namespace detail

/// Runs `args` (args[0] is the executable's path), feeding it no stdin, and waits at most `timeout` [s]
/// (then SIGKILL, timed_out = true).
inline ProcessResult runProcess(const std::vector<std::string>& args, double timeout = 60.0)
{
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0)
    throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error("fork failed");
  if (pid == 0)
  {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    ::dup2(null_fd, 0);
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    auto argv = detail::argvOf(args);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  std::string out, err;
  pollfd fds[2] = { { out_pipe[0], POLLIN, 0 }, { err_pipe[0], POLLIN, 0 } };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  bool timed_out = false;
  int open_fds = 2;
  char buffer[4096];
  while (open_fds > 0)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0)
    {
      timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    if (::poll(fds, 2, static_cast<int>(left.count())) <= 0)
      continue;
    for (int i = 0; i < 2; ++i)
    {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
        continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof(buffer));
      if (n > 0)
      {
        (i == 0 ? out : err).append(buffer, static_cast<std::size_t>(n));
      }
      else
      {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0)
      ::close(fd.fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProcessResult r = detail::statusOf(status);
  r.timed_out = timed_out;
  if (timed_out)
    r.exit_code = -1;
  r.out = std::move(out);
  r.err = std::move(err);
  return r;
}

/// Starts `args` with stdout and stderr appended to `log_path`; returns its pid (wait with waitProcess).
inline pid_t startProcess(const std::vector<std::string>& args, const std::string& log_path)
{
  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error("fork failed");
  if (pid == 0)
  {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    auto argv = detail::argvOf(args);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits at most `timeout` [s] for `pid` (then SIGKILL, timed_out = true).
inline ProcessResult waitProcess(pid_t pid, double timeout)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  int status = 0;
  for (;;)
  {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid)
      return detail::statusOf(status);
    if (std::chrono::steady_clock::now() > deadline)
    {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ProcessResult r = detail::statusOf(status);
      r.timed_out = true;
      r.exit_code = -1;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_PROCESS_UTIL_H
