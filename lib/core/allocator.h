// Process-wide malloc tuning for libtorch workloads.
#pragma once

namespace csi::core {

// Makes glibc keep freed memory in the heap instead of handing it back to the kernel. By
// default every tensor over 128 KiB (one PPO minibatch's activations, say) is mmap'd and
// munmap'd on each use, so each training iteration faults in its pages again: measured in
// bench/train_bench for H1 at 256 envs x 32 steps, the PPO update ran at 28 % of a plain
// GEMM's FLOP rate with two thirds of the CPU time in the kernel, and at 67 % with this. The
// price is a resident size that stays at its peak (freed blocks above 1 GiB at the top of the
// heap are still returned). RunTool calls it for every tool; call it first in other mains.
void RetainFreedMemory();

}  // namespace csi::core
