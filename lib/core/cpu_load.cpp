#include "core/cpu_load.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/log.h"

namespace csi::core {

std::optional<int> ProcsRunning(const std::string& proc_stat) {
  std::istringstream lines(proc_stat);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string key;
    long value = -1;
    if (fields >> key && key == "procs_running") {
      if (!(fields >> value) || value < 0) return std::nullopt;
      return static_cast<int>(value);
    }
  }
  return std::nullopt;
}

std::optional<int> OtherRunnableThreads() {
  // procs_running is an instant: a shell or compiler passing through would read as load, so
  // the least of a few samples 20 ms apart counts only what keeps running.
  if (!FileExists("/proc/stat")) return std::nullopt;
  std::optional<int> least;
  for (int sample = 0; sample < 5; ++sample) {
    if (sample > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::optional<int> running = ProcsRunning(ReadFile("/proc/stat"));
    if (!running) return std::nullopt;
    least = least ? std::min(*least, *running) : *running;
  }
  return std::max(0, *least - 1);
}

std::optional<std::string> OversubscriptionWarning(int threads, int cores, int others) {
  if (threads <= 1 || cores <= 0 || threads + others <= cores) return std::nullopt;
  const int free_cores = std::max(1, cores - others);
  return "--threads " + std::to_string(threads) + " on " + std::to_string(cores) + " cores beside " +
         std::to_string(others) + " busy thread(s) of other processes: threads that wait on each other "
         "every step lose their time slices (two training runs with --threads 2 on two cores: 1.5k "
         "env steps/s each against 4k with --threads 1); hint: --threads " + std::to_string(free_cores) +
         " (the cores left free)";
}

void WarnIfOversubscribed(int threads) {
  const std::optional<int> others = OtherRunnableThreads();
  if (!others) return;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  if (const auto warning = OversubscriptionWarning(threads, cores, *others)) LogWarning(*warning);
}

}  // namespace csi::core
