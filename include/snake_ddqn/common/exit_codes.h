// The exit status of every program of the package (nodes, tools, benchmarks), so that scripts can tell a
// user's mistake from a failure of the run.
#ifndef SNAKE_DDQN_COMMON_EXIT_CODES_H
#define SNAKE_DDQN_COMMON_EXIT_CODES_H

namespace snake_ddqn
{
/// Done, or stopped early by SIGINT/SIGTERM after saving what it had.
constexpr int kExitSuccess = 0;
/// The run failed: the physics blew up (snake_probe), learning diverged, a file could not be written.
constexpr int kExitRuntimeFailure = 1;
/// Bad input: a wrong argument, parameter or configuration file, an unknown terrain, a missing or corrupt
/// checkpoint, a run directory that already holds a run. Nothing was run.
constexpr int kExitBadInput = 2;

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_EXIT_CODES_H
