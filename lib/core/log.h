// Leveled logging to stderr, prefixed with the running tool's name.
#pragma once

#include <sstream>
#include <string>

namespace csi::core {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3, kQuiet = 4 };

// Parses "debug|info|warning|error|quiet"; throws UsageError otherwise.
LogLevel ParseLogLevel(const std::string& text);
void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();

// The name that prefixes every line ("csi-retarget"); set once by RunTool.
void SetToolName(const std::string& name);
const std::string& ToolName();

void LogMessage(LogLevel level, const std::string& message);
// "== heading ==": one per phase of a stage.
void LogHeading(const std::string& heading);
// Warnings are counted so a stage can report numerical trouble at its end.
int WarningCount();

namespace internal {
template <typename... Args>
std::string Concat(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}
}  // namespace internal

template <typename... Args>
void LogDebug(const Args&... args) {
  if (GetLogLevel() <= LogLevel::kDebug) LogMessage(LogLevel::kDebug, internal::Concat(args...));
}
template <typename... Args>
void LogInfo(const Args&... args) {
  if (GetLogLevel() <= LogLevel::kInfo) LogMessage(LogLevel::kInfo, internal::Concat(args...));
}
template <typename... Args>
void LogWarning(const Args&... args) {
  LogMessage(LogLevel::kWarning, internal::Concat(args...));
}

}  // namespace csi::core
