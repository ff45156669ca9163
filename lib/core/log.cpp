#include "core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "core/error.h"

namespace csi::core {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::kInfo)};
std::atomic<int> g_warnings{0};
std::string g_tool = "csi";
std::mutex g_mutex;
}  // namespace

LogLevel ParseLogLevel(const std::string& text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warning") return LogLevel::kWarning;
  if (text == "error") return LogLevel::kError;
  if (text == "quiet") return LogLevel::kQuiet;
  throw UsageError("unknown log level '" + text + "'", "use one of debug, info, warning, error, quiet");
}

void SetLogLevel(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel GetLogLevel() { return static_cast<LogLevel>(g_level.load()); }
void SetToolName(const std::string& name) { g_tool = name; }
const std::string& ToolName() { return g_tool; }
int WarningCount() { return g_warnings.load(); }

void LogMessage(LogLevel level, const std::string& message) {
  if (level == LogLevel::kWarning) ++g_warnings;
  if (static_cast<int>(level) < g_level.load()) return;
  const char* tag = "";
  switch (level) {
    case LogLevel::kDebug: tag = "debug: "; break;
    case LogLevel::kWarning: tag = "warning: "; break;
    case LogLevel::kError: tag = "error: "; break;
    default: break;
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%s: %s%s\n", g_tool.c_str(), tag, message.c_str());
}

void LogHeading(const std::string& heading) {
  if (GetLogLevel() > LogLevel::kInfo) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%s: == %s ==\n", g_tool.c_str(), heading.c_str());
}

}  // namespace csi::core
