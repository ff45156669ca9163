// What the machine can hold, checked before a large allocation is made: a `--replay_size` of 1e9
// asked libgomp for 224 GB and ended, after a long wait, in "Out of memory" (exit 1).
#pragma once

#include <cstdint>
#include <string>

namespace csi::core {

// Physical memory of this machine in bytes (0 where unknown).
uint64_t PhysicalMemoryBytes();

// UsageError (exit 2) when `bytes` exceed this machine's physical memory: "`what` needs 224.0
// GB; this machine has 23.4 GB", with `hint`. Nothing where the memory is unknown.
void RequireMemory(double bytes, const std::string& what, const std::string& hint);

}  // namespace csi::core
