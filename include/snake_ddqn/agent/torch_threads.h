// Torch thread settings, applied once per process. Torch-free header; implemented in snake_ddqn_agent.
#ifndef SNAKE_DDQN_AGENT_TORCH_THREADS_H
#define SNAKE_DDQN_AGENT_TORCH_THREADS_H

namespace snake_ddqn
{
/// Sets torch's intra-op threads (and OpenBLAS's, which libtorch's BLAS uses directly) to `intra_op`, and the
/// inter-op threads to `inter_op` on the first call only: libtorch throws on a second
/// at::set_num_interop_threads. Returns false when a later call asked for another inter-op count (the
/// first one stays in effect). Called by the Trainer's constructor; call it earlier to choose yourself.
bool configureTorchThreads(int intra_op, int inter_op);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_TORCH_THREADS_H
