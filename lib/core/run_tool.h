// The one wrapper every tool's main() goes through: options, logging, SIGINT, errors -> exit codes.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace csi::core {

struct ToolSpec {
  std::string name;         // "csi-inspect"
  std::string description;  // one line for --help
};

// Registers options through `register_options`, parses (with --config and --log_level), echoes
// the resolved options, then calls `run`. Every exception becomes the documented exit code and
// the one error shape `tool: error: message` + `hint: ...` on stderr. `--help` exits 0.
int RunTool(int argc, char** argv, const ToolSpec& spec, const std::function<void(CLI::App&)>& register_options,
            const std::function<void()>& run);

// Prints an error in the house shape and returns its exit code; used by RunTool and tests.
int ReportError(const std::string& message, const std::string& hint, int exit_code);

}  // namespace csi::core
