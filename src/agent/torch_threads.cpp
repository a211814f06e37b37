#include "snake_ddqn/agent/torch_threads.h"

#include <dlfcn.h>

#include <ATen/Parallel.h>

#include <mutex>

namespace snake_ddqn
{
namespace
{
std::mutex g_mutex;
int g_interop = 0;  // 0 = not set yet by us

void setBlasThreads(int threads)
{
  // libtorch here calls OpenBLAS (pthread build) directly for GEMM; OpenBLAS keeps its own thread pool,
  // which at::set_num_threads does not control. Look the setter up at run time so that another BLAS works.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(threads);
}
}  // namespace

bool configureTorchThreads(int intra_op, int inter_op)
{
  std::lock_guard<std::mutex> lock(g_mutex);
  at::set_num_threads(intra_op);
  setBlasThreads(intra_op);
  if (g_interop == 0)
  {
    try
    {
      at::set_num_interop_threads(inter_op);
      g_interop = inter_op;
    }
    catch (const c10::Error&)
    {
      // Someone else in this process set it (or started inter-op work) first.
      g_interop = at::get_num_interop_threads();
    }
  }
  return g_interop == inter_op;
}

}  // namespace snake_ddqn
