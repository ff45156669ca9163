// Fuzz target: a tool's --config YAML (data/train/*.yaml for csi-train), parsed by the tools'
// own option path (core::AddCommonOptions' YAML overlay, then CLI11's conversions) into options
// of each kind csi-train has. A csi error or CLI11's parse error (exit 2: RunTool reports it
// with the option's name) is a refusal; anything else is a finding.
#include <CLI/CLI.hpp>

#include "core/options.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".yaml");
  csi::fuzz::Expect([&] {
    CLI::App app("fuzz", "csi-fuzz");
    std::string log_level = "info", method = "csi";
    int num_envs = 256;
    double learning_rate = 2e-4;
    uint64_t seed = 1;
    bool standardize = false;
    std::vector<std::string> labels;
    csi::core::AddCommonOptions(app, &log_level);
    app.add_option("--num_envs", num_envs);
    app.add_option("--learning_rate", learning_rate);
    app.add_option("--method", method);
    app.add_option("--label", labels);
    app.add_flag("--standardize", standardize);
    csi::core::AddSeedOption(app, &seed);
    try {
      const char* argv[] = {"csi-fuzz", "--config", path.c_str()};
      app.parse(3, const_cast<char**>(argv));
      csi::core::ResolvedOptions(app);
    } catch (const CLI::ParseError&) {  // RunTool: exit 2 with CLI11's message
    }
  });
  return 0;
}
