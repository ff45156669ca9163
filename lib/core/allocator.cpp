#include "core/allocator.h"

#include <malloc.h>

namespace csi::core {

void RetainFreedMemory() {
  mallopt(M_MMAP_MAX, 0);             // large blocks come from the heap too, and are reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // shrink the heap only past 1 GiB of free top
}

}  // namespace csi::core
