#include "core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "core/log.h"

namespace csi::core {

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0) || std::isinf(seconds)) return "--:--";
  long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

std::string FormatRate(double value) {
  const char* suffix = "";
  if (value >= 1e9) { value /= 1e9; suffix = "G"; }
  else if (value >= 1e6) { value /= 1e6; suffix = "M"; }
  else if (value >= 1e3) { value /= 1e3; suffix = "k"; }
  char buf[32];
  std::snprintf(buf, sizeof buf, value >= 100 ? "%.0f%s" : (value >= 10 ? "%.1f%s" : "%.2f%s"), value, suffix);
  return buf;
}

std::string Progress::FormatLine(const std::string& label, int64_t done, int64_t total, const std::string& unit,
                                 double elapsed_s) {
  double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
  double eta = (rate > 0 && total > 0) ? (total - done) / rate : -1.0;
  char buf[256];
  int pct = total > 0 ? static_cast<int>(100.0 * done / total) : 0;
  std::snprintf(buf, sizeof buf, "[%s] %d%% %lld/%lld %s  %s %s/s  eta %s", label.c_str(), pct,
                static_cast<long long>(done), static_cast<long long>(total), unit.c_str(), FormatRate(rate).c_str(),
                unit.c_str(), FormatDuration(eta).c_str());
  return buf;
}

Progress::Progress(std::string label, int64_t total, std::string unit)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)) {
  tty_ = ::isatty(STDERR_FILENO) == 1;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { Finish(); }

void Progress::Update(int64_t done) {
  done_ = done;
  if (GetLogLevel() > LogLevel::kInfo) return;
  auto now = std::chrono::steady_clock::now();
  double since_print = std::chrono::duration<double>(now - last_print_).count();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  if (tty_) {
    if (since_print < 0.1) return;
    std::fprintf(stderr, "\r%s\033[K", FormatLine(label_, done_, total_, unit_, elapsed).c_str());
  } else {
    if (since_print < line_interval_s_) return;
    std::fprintf(stderr, "%s\n", FormatLine(label_, done_, total_, unit_, elapsed).c_str());
  }
  std::fflush(stderr);
  last_print_ = now;
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (GetLogLevel() > LogLevel::kInfo) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = FormatLine(label_, done_, total_, unit_, elapsed);
  line = line.substr(0, line.rfind("  eta ")) + "  in " + FormatDuration(elapsed);
  std::fprintf(stderr, tty_ ? "\r%s\033[K\n" : "%s\n", line.c_str());
}

}  // namespace csi::core
