#include "core/memory.h"

#include <unistd.h>

#include <cstdio>

#include "core/error.h"

namespace csi::core {

uint64_t PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(page) : 0;
}

void RequireMemory(double bytes, const std::string& what, const std::string& hint) {
  const uint64_t have = PhysicalMemoryBytes();
  if (have == 0 || !(bytes > static_cast<double>(have))) return;
  char text[64];
  std::snprintf(text, sizeof text, " needs %.1f GB; this machine has %.1f GB", bytes / 1e9, have / 1e9);
  throw UsageError(what + text, hint);
}

}  // namespace csi::core
