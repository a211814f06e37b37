#!/usr/bin/env python3
"""Benchmark: the Double-DQN update of the paper (batch 64, the Fig. 6 network, Adam, MSE) written in
Python with PyTorch, as a Python user writes it; the reference of src/tools/bench_ddqn.cpp (its "plain"
update is the same code in libtorch; its "agent" update is the project's).

The replay memory holds 30000 random transitions (uniform bins and actions, 2 % terminal) as NumPy columns;
an update samples 64 distinct slots (random.sample, as the paper's Python set-up), gathers the encoded 6 x 121
inputs from a precomputed table, and takes one Double-DQN step (Eq. 7). FLOPs counted as in bench_ddqn.cpp.

  bench_ddqn_torch.py [--threads N] [--updates K] [--reps R]

--threads sets torch.set_num_threads and OpenBLAS's threads (through OPENBLAS_NUM_THREADS, read when torch
loads it). Prints "RESULT key value unit" lines. Needs Debian's python3-torch (the same libtorch 1.13).
"""
import argparse
import os
import random
import statistics
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--updates", type=int, default=300)
    parser.add_argument("--reps", type=int, default=5)
    args = parser.parse_args()
    # Before torch is imported: OpenBLAS sizes its thread pool when it loads.
    os.environ["OPENBLAS_NUM_THREADS"] = str(args.threads)
    os.environ["OMP_NUM_THREADS"] = str(args.threads)
    try:
        import numpy as np
        import torch
        import torch.nn as nn
        import torch.nn.functional as F
    except ImportError as e:
        sys.stderr.write(f"bench_ddqn_torch.py: {e} (scripts/bench.sh installs python3-torch)\n")
        sys.exit(3)
    torch.set_num_threads(args.threads)
    torch.set_num_interop_threads(1)
    torch.manual_seed(1)
    random.seed(3)

    bins, rows, actions, batch, capacity = 121, 6, 3, 64, 30000
    gamma, lr, eps = 0.98, 0.00025, 1e-7

    class QNet(nn.Module):
        """Fig. 6: 1@6x121 -> conv 32 k2 s2 + ReLU -> 32@3x60 -> 5760 -> 64 + ReLU -> 3."""

        def __init__(self):
            super().__init__()
            self.conv = nn.Conv2d(1, 32, 2, stride=2)
            self.fc1 = nn.Linear(32 * 3 * 60, 64)
            self.fc2 = nn.Linear(64, actions)

        def forward(self, x):
            x = F.relu(self.conv(x)).flatten(1)
            return self.fc2(F.relu(self.fc1(x)))

    # Eq. 11: 1 at the bin, 0.75 and 0.5 at its neighbours, replicated over 6 rows.
    table = np.zeros((bins, 1, rows, bins), dtype=np.float32)
    for i in range(bins):
        for d, v in ((0, 1.0), (1, 0.75), (2, 0.5)):
            for j in {i - d, i + d}:
                if 0 <= j < bins:
                    table[i, 0, :, j] = v
    table = torch.from_numpy(table)

    rng = np.random.default_rng(42)
    states = rng.integers(0, bins, capacity)
    acts = rng.integers(0, actions, capacity)
    nexts = rng.integers(0, bins, capacity)
    done = (rng.integers(0, 50, capacity) == 0).astype(np.float32)
    rewards = np.where(done > 0, 100.0, -1.0 - 9.0 * rng.random(capacity)).astype(np.float32)

    online, target = QNet(), QNet()
    target.load_state_dict(online.state_dict())
    for p in target.parameters():
        p.requires_grad_(False)
    opt = torch.optim.Adam(online.parameters(), lr=lr, eps=eps)

    def update():
        idx = np.fromiter(random.sample(range(capacity), batch), dtype=np.int64, count=batch)
        s = table[torch.from_numpy(states[idx])]
        s2 = table[torch.from_numpy(nexts[idx])]
        a = torch.from_numpy(acts[idx]).unsqueeze(1)
        r = torch.from_numpy(rewards[idx])
        d = torch.from_numpy(done[idx])
        with torch.no_grad():
            best = online(s2).argmax(1, keepdim=True)
            y = r + gamma * (1.0 - d) * target(s2).gather(1, best).squeeze(1)
        q = online(s).gather(1, a).squeeze(1)
        loss = F.mse_loss(q, y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        return loss.item()

    for _ in range(30):
        update()
    rates, cpu_rates = [], []
    for _ in range(args.reps):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(args.updates):
            update()
        rates.append(args.updates / (time.perf_counter() - t0))
        cpu_rates.append(args.updates / (time.process_time() - c0))
    rates.sort()
    n = len(rates)
    ups = rates[n // 2] if n % 2 else 0.5 * (rates[n // 2 - 1] + rates[n // 2])
    flop = 5.0 * batch * 2.0 * (23040 + 368640 + 192)
    key = f"python_t{args.threads}_"
    print(f"RESULT {key}updates_per_s {ups:.6g} updates/s")
    print(f"RESULT {key}update_ms {1e3 / ups:.6g} ms")
    print(f"RESULT {key}cpu_updates_per_s {statistics.median(cpu_rates):.6g} updates/s(cpu)")
    print(f"RESULT {key}gflops {flop * ups * 1e-9:.6g} GFLOP/s")
    print(f"RESULT python_torch_version 0 {torch.__version__}")


if __name__ == "__main__":
    main()
