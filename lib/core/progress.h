// Progress of a long loop: a live bar on a TTY, throttled plain lines with rate and ETA otherwise.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace csi::core {

class Progress {
 public:
  // `label` prefixes lines ("[retarget] 41% 820/2000 frames  5.2k frames/s  eta 0:00:10").
  Progress(std::string label, int64_t total, std::string unit);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports `done` units finished so far; prints only when the throttle allows.
  void Update(int64_t done);
  // Prints the final line with elapsed time (also done by the destructor).
  void Finish();

  // Minimum seconds between plain (non-TTY) lines; the default is 10 s.
  void set_line_interval_s(double seconds) { line_interval_s_ = seconds; }
  // Formats one status line; public so tests check the format without a clock.
  static std::string FormatLine(const std::string& label, int64_t done, int64_t total, const std::string& unit,
                                double elapsed_s);

 private:
  std::string label_;
  int64_t total_;
  std::string unit_;
  int64_t done_ = 0;
  bool tty_ = false;
  bool finished_ = false;
  double line_interval_s_ = 10.0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// "0:42:10" for seconds; "--:--" for unknown (negative or infinite).
std::string FormatDuration(double seconds);
// "5.2k", "12.0M": three significant figures with an SI suffix.
std::string FormatRate(double value);

}  // namespace csi::core
