// csi-command: language-directed skill control. Free text picks a skill through zero-shot
// entailment against the dataset's captions (lib/language); with a checkpoint, a rollout in
// simulation switches skills as scripted or typed commands arrive.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace csi::command {

struct Options {
  std::string dataset;     // captions (default with --checkpoint: the checkpoint's dataset)
  std::string checkpoint;  // csi-train checkpoint: roll out under the commands
  std::string text;        // one command: ranked skills as JSON on stdout
  std::string script;      // lines "time_s<TAB>text"
  bool interactive = false;  // commands from stdin, each applied now and held for --hold seconds
  std::string output;      // trajectories .npz (script / interactive)
  std::string robot;
  std::string backend = "wordnet";  // wordnet (built in) or nli (TorchScript model, --model)
  std::string model;                // NLI model directory
  std::string wordnet;              // WordNet dict directory (default $CSI_WORDNET_DIR or /usr/share/wordnet)
  std::string hypothesis_template;  // default: "{}" for wordnet, "This example is {}." for nli
  double threshold = 0.0;           // below: keep the current skill (or --fallback)
  std::string fallback;             // skill name or index used when unsure and none is current
  std::string initial;              // skill before the first command (default: fallback, else 0)
  double duration = 0.0;            // script: seconds in all (default: last command + --hold)
  double hold = 4.0;                // seconds after the last (interactive: each) command
  double max_duration = 600.0;      // interactive: the longest session
  bool stochastic = false;
  int threads = 2;
  uint64_t seed = 1;

  void Register(CLI::App& app);
  void Check() const;
};

// A scripted command: when (seconds from the start) and what.
struct ScriptLine {
  double time_s = 0;
  std::string text;
  int line = 0;
};
// Parses "time_s<TAB>text" lines ('#' comments and blank lines skipped); times must not decrease
// and lie within a day.
// FormatError naming the file and line.
std::vector<ScriptLine> ParseScript(const std::string& path);

void Run(const Options& options);

}  // namespace csi::command
