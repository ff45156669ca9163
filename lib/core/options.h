// Command-line options: CLI11 with a `--config file.yaml` overlay and the resolved values as JSON.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace csi::core {

// CLI11 config formatter for YAML: a flat map of `long_option_name: value` (scalars or lists).
// Values given on the command line win over the file; unknown keys are an error (exit 2).
class YamlConfig : public CLI::Config {
 public:
  std::string to_config(const CLI::App* app, bool default_also, bool write_description,
                        std::string prefix) const override;
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override;
};

// Adds `--config FILE.yaml` and `--log_level` to an app; every tool gets them through RunTool.
void AddCommonOptions(CLI::App& app, std::string* log_level);

// Options several tools share: one spelling, type and meaning each. `what` says what the
// threads run in this tool.
CLI::Option* AddThreadsOption(CLI::App& app, int* threads, const std::string& what);
CLI::Option* AddSeedOption(CLI::App& app, uint64_t* seed);
CLI::Option* AddPackagePathOption(CLI::App& app, std::vector<std::string>* package_paths);

// Every option's final value by long name (command line > config file > default), typed:
// integers, reals and booleans become JSON numbers/booleans, repeated options arrays.
nlohmann::json ResolvedOptions(const CLI::App& app);

// What produced the current process's outputs: {tool, version, git_commit, options}.
// RunTool sets it; artifact writers record it. Tests that call Run() directly get tool "csi-test".
void SetInvocation(const std::string& tool, const nlohmann::json& options);
const nlohmann::json& Invocation();

}  // namespace csi::core
