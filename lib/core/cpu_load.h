// Whether a multi-threaded stage will share its cores: a training run with --threads 2 beside a
// second busy process on two cores runs at a quarter of its speed (1.5k instead of 5.6-6.0k env
// steps/s, docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md "Throughput"), because its threads meet at a barrier every physics
// step and each wait loses a time slice to the other process. Two runs with --threads 1 each
// keep 4.0-4.4k steps/s apiece. The stage cannot fix that; it can say so at its start.
#pragma once

#include <optional>
#include <string>

namespace csi::core {

// Runnable threads in /proc/stat's text (its "procs_running" line, which counts the reader
// too); nullopt where the line is missing or malformed.
std::optional<int> ProcsRunning(const std::string& proc_stat);

// Runnable threads of other processes now: the least of a few samples of /proc/stat, less the
// caller's one running thread (a tool calls it before it starts its own workers). nullopt
// where /proc/stat cannot be read (not Linux).
std::optional<int> OtherRunnableThreads();

// The warning for `threads` worker threads on `cores` cores beside `others` runnable threads of
// other processes; nullopt where they fit (threads + others <= cores) or threads is 1.
std::optional<std::string> OversubscriptionWarning(int threads, int cores, int others);

// Logs OversubscriptionWarning for this machine's cores and load, if any.
void WarnIfOversubscribed(int threads);

}  // namespace csi::core
