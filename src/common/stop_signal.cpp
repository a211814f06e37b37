#include "snake_ddqn/common/stop_signal.h"

#include <csignal>

namespace snake_ddqn
{
namespace
{
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void handleStopSignal(int signal_number)
{
  if (g_stop_signal)
  {
    // Second request: the user insists; leave now.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_stop_signal = signal_number;
}
}  // namespace

void installStopSignalHandlers()
{
  std::signal(SIGINT, handleStopSignal);
  std::signal(SIGTERM, handleStopSignal);
}

bool stopSignalReceived()
{
  return g_stop_signal != 0;
}
}  // namespace snake_ddqn
