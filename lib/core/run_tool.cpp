#include "core/run_tool.h"

#include <chrono>
#include <cstdio>
#include <new>

#include "core/allocator.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/options.h"
#include "core/progress.h"

namespace csi::core {

int ReportError(const std::string& message, const std::string& hint, int exit_code) {
  // A library exception may carry no text: the line still says what happened and what to try.
  const bool silent = message.find_first_not_of(" \t\r\n") == std::string::npos;
  const std::string line = silent ? "failed without a message (exit " + std::to_string(exit_code) + ")" : message;
  std::fprintf(stderr, "%s: error: %s\n", ToolName().c_str(), line.c_str());
  if (!hint.empty()) {
    std::fprintf(stderr, "hint: %s\n", hint.c_str());
  } else if (silent) {
    std::fprintf(stderr, "hint: rerun with --log_level debug to see the last step it reached\n");
  }
  return exit_code;
}

int RunTool(int argc, char** argv, const ToolSpec& spec, const std::function<void(CLI::App&)>& register_options,
            const std::function<void()>& run) {
  SetToolName(spec.name);
  RetainFreedMemory();
  InstallInterruptHandler();
  auto start = std::chrono::steady_clock::now();
  try {
    CLI::App app(spec.description, spec.name);
    app.option_defaults()->always_capture_default();
    std::string log_level = "info";
    AddCommonOptions(app, &log_level);
    register_options(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::printf("%s", app.help().c_str());
      return 0;
    } catch (const CLI::CallForAllHelp&) {
      std::printf("%s", app.help("", CLI::AppFormatMode::All).c_str());
      return 0;
    } catch (const CLI::ParseError& e) {
      return ReportError(e.what(), "run '" + spec.name + " --help' for the options", static_cast<int>(ExitCode::kUsage));
    }
    SetLogLevel(ParseLogLevel(log_level));
    // Recorded as valid UTF-8 (a path may hold any bytes; config.json and the log line are JSON).
    nlohmann::json options = nlohmann::json::parse(
        ResolvedOptions(app).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    SetInvocation(spec.name, options);
    LogInfo("options: ", options.dump());
    run();
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string warnings = WarningCount() > 0 ? " with " + std::to_string(WarningCount()) + " warning(s)" : "";
    LogInfo("done in ", FormatDuration(elapsed), warnings);
    return 0;
  } catch (const Error& e) {
    return ReportError(e.what(), e.hint(), static_cast<int>(e.code()));
  } catch (const nlohmann::json::exception& e) {
    // A JSON input whose value has another type or bytes than its reader expected, where no
    // reader's own check named it: still a bad input (exit 4), not an internal failure.
    return ReportError(std::string("a JSON input holds a value of an unexpected type or encoding (") + e.what() + ")",
                       "check the JSON files the command reads (sidecars, metrics, meta.json)",
                       static_cast<int>(ExitCode::kBadFormat));
  } catch (const std::bad_alloc&) {
    return ReportError("out of memory", "reduce the batch or the number of environments",
                       static_cast<int>(ExitCode::kFailure));
  } catch (const std::exception& e) {
    return ReportError(e.what(), "", static_cast<int>(ExitCode::kFailure));
  }
}

}  // namespace csi::core
