#include "command/command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/options.h"
#include "command/torch_module.h"
#include "formats/artifact.h"
#include "formats/checkpoint_header.h"
#include "language/lexical_entailment.h"
#include "language/skill_selector.h"

namespace csi::command {

void Options::Register(CLI::App& app) {
  app.add_option("--dataset", dataset, "dataset .npz whose captions the text is matched against");
  app.add_option("--checkpoint", checkpoint, "csi-train checkpoint: roll out under the commands");
  app.add_option("--text", text, "one command: print the ranked skills as JSON");
  app.add_option("--script", script, "commands file, lines 'time_s<TAB>text'");
  app.add_flag("--interactive", interactive, "read commands from stdin, each applied at once and held --hold s");
  app.add_option("-o,--output", output, "trajectories .npz to write (--script, --interactive)");
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml)");
  app.add_option("--backend", backend, "wordnet (built in) or nli (TorchScript model in --model)");
  app.add_option("--model", model, "NLI model directory: model.pt, tokenizer files, config.json");
  app.add_option("--wordnet", wordnet, "WordNet dict directory (default $CSI_WORDNET_DIR or /usr/share/wordnet)");
  app.add_option("--template", hypothesis_template, "hypothesis template with {} for the caption");
  app.add_option("--threshold", threshold, "confidence below which the current skill (or --fallback) stays");
  app.add_option("--fallback", fallback, "skill (name or index) when unsure and none is current");
  app.add_option("--initial", initial, "skill before the first command (default: --fallback, else 0)");
  app.add_option("--duration", duration, "script: seconds in all (default: last command + --hold)");
  app.add_option("--hold", hold, "seconds after the last command (interactive: after each)");
  app.add_option("--max_duration", max_duration, "interactive: the longest session in seconds");
  app.add_flag("--stochastic", stochastic, "sample actions (default: the mean action)");
  core::AddThreadsOption(app, &threads, "environment threads");
  core::AddSeedOption(app, &seed);
}

void Options::Check() const {
  const int modes = !text.empty() + !script.empty() + interactive;
  if (modes != 1) throw core::UsageError("give exactly one of --text, --script and --interactive");
  if (text.empty() && checkpoint.empty()) throw core::UsageError("--script and --interactive roll out a policy: give --checkpoint");
  if (text.empty() && output.empty()) throw core::UsageError("--script and --interactive need -o trajectories.npz");
  if (!output.empty() && (output.size() < 4 || output.substr(output.size() - 4) != ".npz")) {
    throw core::UsageError("output '" + output + "' must end in .npz");
  }
  if (text.empty() == false && dataset.empty() && checkpoint.empty()) throw core::UsageError("--text needs --dataset (or --checkpoint)");
  if (backend != "wordnet" && backend != "nli") throw core::UsageError("--backend '" + backend + "' is neither wordnet nor nli");
  if (backend == "nli" && model.empty()) throw core::UsageError("--backend nli needs --model DIR", "docs/tools/csi-command.md, Language models");
  if (!(hold > 0) || duration < 0 || !(max_duration > 0) || threads < 1) {
    throw core::UsageError("--hold and --max_duration must be positive, --duration >= 0, --threads >= 1");
  }
}

// A day: longer would overflow the control steps the times become.
constexpr double kMaxScriptSeconds = 86400.0;

std::vector<ScriptLine> ParseScript(const std::string& path) {
  if (!core::FileExists(path)) throw core::InputError("command script '" + path + "' not found");
  std::istringstream in(core::ReadFile(path));
  std::vector<ScriptLine> lines;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const size_t tab = line.find('\t');
    char* end = nullptr;
    const std::string time = line.substr(0, tab);
    const double t = std::strtod(time.c_str(), &end);
    if (tab == std::string::npos || end == time.c_str() || *end != '\0' || !(t >= 0) || !std::isfinite(t)) {
      throw core::FormatError(path + ":" + std::to_string(number) + ": '" + line + "' is not 'time_s<TAB>text'",
                              "e.g. '2.5\\twave with your left hand'");
    }
    if (t > kMaxScriptSeconds) {
      throw core::FormatError(path + ":" + std::to_string(number) + ": time " + time + " s is past the longest script (" +
                                  std::to_string(static_cast<int>(kMaxScriptSeconds)) + " s)",
                              "times are seconds from the start of the rollout");
    }
    ScriptLine s{t, line.substr(tab + 1), number};
    if (s.text.find_first_not_of(" \t") == std::string::npos) throw core::FormatError(path + ":" + std::to_string(number) + ": empty command text");
    if (!lines.empty() && t < lines.back().time_s) {
      throw core::FormatError(path + ":" + std::to_string(number) + ": time " + time + " s comes before the previous command's " +
                              std::to_string(lines.back().time_s) + " s", "list the commands in time order");
    }
    lines.push_back(s);
  }
  if (lines.empty()) throw core::FormatError(path + ": no commands");
  return lines;
}

namespace {

int SkillIndex(const std::vector<language::SkillCaptions>& skills, const std::string& name, const char* option) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  for (size_t k = 0; k < skills.size(); ++k)
    if (lower(skills[k].name) == lower(name)) return static_cast<int>(k);
  char* end = nullptr;
  const long index = std::strtol(name.c_str(), &end, 10);
  if (end != name.c_str() && *end == '\0' && index >= 0 && index < static_cast<long>(skills.size())) return static_cast<int>(index);
  std::string names;
  for (const auto& s : skills) names += (names.empty() ? "" : ", ") + s.name;
  throw core::UsageError(std::string(option) + " '" + name + "' is not a skill of the dataset", "one of: " + names);
}

std::shared_ptr<language::EntailmentScorer> MakeScorer(const Options& options) {
  if (options.backend == "nli") return LoadTorchModule().NliScorer(options.model);
  const std::string dir = options.wordnet.empty() ? language::WordNet::DefaultDirectory() : options.wordnet;
  return std::make_shared<language::LexicalEntailment>(std::make_shared<const language::WordNet>(dir));
}

}  // namespace

void Run(const Options& options) {
  options.Check();
  nlohmann::json header;
  if (!options.checkpoint.empty()) header = formats::ReadCheckpointHeader(options.checkpoint);
  const std::string dataset_path = options.dataset.empty() ? header.value("dataset", std::string()) : options.dataset;
  formats::Artifact dataset = formats::ReadArtifact(dataset_path, "dataset");
  std::vector<language::SkillCaptions> skills = formats::SkillsOfDataset(dataset);
  if (!header.is_null()) {
    std::vector<std::string> names;
    for (const auto& s : skills) names.push_back(s.name);
    if (header["label_names"].get<std::vector<std::string>>() != names) {
      throw core::FormatError("dataset '" + dataset_path + "' names other skills than checkpoint '" + options.checkpoint + "'",
                              "use the dataset the policy was trained on");
    }
  }
  language::SelectorOptions selector_options;
  selector_options.threshold = options.threshold;
  selector_options.fallback = options.fallback.empty() ? -1 : SkillIndex(skills, options.fallback, "--fallback");
  selector_options.hypothesis_template =
      !options.hypothesis_template.empty() ? options.hypothesis_template : options.backend == "nli" ? "This example is {}." : "{}";
  const std::shared_ptr<language::EntailmentScorer> scorer = MakeScorer(options);
  language::ZeroShotSkillSelector selector(skills, scorer, selector_options);

  if (!options.text.empty()) {
    nlohmann::json out = selector.Select(options.text).ToJson();
    out["text"] = options.text;
    out["backend"] = scorer->name();
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }

  const TorchModule& torch_module = LoadTorchModule();
  const double fps = torch_module.ControlRate(header);
  auto to_step = [&](double seconds) { return static_cast<int64_t>(std::llround(seconds * fps)); };
  std::vector<ScriptLine> script;
  double duration = options.max_duration;
  if (!options.script.empty()) {
    script = ParseScript(options.script);
    duration = options.duration > 0 ? options.duration : script.back().time_s + options.hold;
    if (to_step(script.back().time_s) >= to_step(duration)) {
      throw core::UsageError("--duration " + std::to_string(duration) + " s ends before the last command at " +
                             std::to_string(script.back().time_s) + " s");
    }
  }
  int current = !options.initial.empty() ? SkillIndex(skills, options.initial, "--initial")
                : selector_options.fallback >= 0 ? selector_options.fallback : 0;
  nlohmann::json commands = nlohmann::json::array();
  auto apply = [&](const std::string& text, double time_s, int64_t step) {
    language::Selection s = selector.Select(text, current);
    current = s.selected;
    nlohmann::json entry = {{"step", step}, {"time_s", time_s}, {"text", text}, {"label", s.selected},
                            {"name", skills[s.selected].name}, {"confidence", s.confidence}, {"confident", s.confident}};
    commands.push_back(entry);
    core::LogInfo("t=", time_s, " s: '", text, "' -> ", skills[s.selected].name, " (", s.confidence, ")");
    return entry;
  };

  size_t next = 0;
  int64_t next_read = 0, end_step = -1;
  policy::RolloutOptions rollout;
  rollout.checkpoint = options.checkpoint;
  rollout.dataset = dataset_path;
  rollout.robot = options.robot;
  rollout.output = options.output;
  rollout.num_trajectories = 1;
  rollout.batch = 1;
  rollout.steps = static_cast<int>(std::max<int64_t>(2, to_step(duration)));
  rollout.stochastic = options.stochastic;
  rollout.threads = options.threads;
  rollout.seed = options.seed;
  formats::Artifact trajectories = torch_module.Rollout(rollout, [&](int64_t, int64_t t, int, std::vector<int>* labels) {
    if (options.interactive) {
      if (t == end_step) return false;
      if (t == next_read) {
        std::string line;
        if (!std::getline(std::cin, line)) {
          if (commands.empty()) throw core::UsageError("--interactive read no command from stdin");
          return false;
        }
        if (!line.empty() && line.back() == '\r') line.pop_back();
        nlohmann::json entry = apply(line, t / fps, t);
        std::printf("%s\n", entry.dump().c_str());
        std::fflush(stdout);
        next_read = t + to_step(options.hold);
      }
    } else {
      while (next < script.size() && to_step(script[next].time_s) <= t) {
        apply(script[next].text, script[next].time_s, t);
        ++next;
      }
    }
    (*labels)[0] = current;
    return true;
  });
  trajectories.meta()["schedule"] = "commands";
  trajectories.meta()["commands"] = commands;
  trajectories.meta()["language_backend"] = scorer->name();
  if (!options.script.empty()) trajectories.AddInput(options.script);
  formats::WriteArtifact(options.output, trajectories);
  if (!options.interactive) std::printf("%s\n", options.output.c_str());
  else core::LogInfo("wrote ", options.output);
}

}  // namespace csi::command
