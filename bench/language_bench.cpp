// Accuracy of language-directed skill selection on data/language/commands.tsv: each command's
// chosen skill against the one a person means, over its task's captions (data/skills/TASK.yaml).
// Goal (issue 10): >= 80 % with the built-in WordNet backend. Also prints the time per command.
//   language_bench [commands.tsv ...] [--model DIR]   (--model: the TorchScript NLI backend instead)
// Default: data/language/commands.tsv (the captions were tuned on it) and
// commands_heldout.tsv (written afterwards, never tuned on), each reported on its own.
#include <cstdio>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "language/lexical_entailment.h"
#include "language/nli_entailment.h"
#include "language/skill_selector.h"
#include "skills/manifest.h"
#include "timing.h"

using namespace csi;

namespace {

// Skills in the dataset's label order: first appearance in the manifest, mirrors after their clip.
std::vector<language::SkillCaptions> SkillsOfManifest(const std::string& path) {
  skills::Manifest manifest = skills::LoadManifest(path, "data/external");
  std::vector<language::SkillCaptions> out;
  auto add = [&](const std::string& label, const std::vector<std::string>& captions) {
    for (auto& s : out) {
      if (s.name == label) {
        s.captions.insert(s.captions.end(), captions.begin(), captions.end());
        return;
      }
    }
    out.push_back({label, captions});
  };
  for (const auto& clip : manifest.clips) {
    add(clip.label, clip.captions);
    if (!clip.mirror_label.empty()) add(clip.mirror_label, clip.mirror_captions);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string model;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--model" && i + 1 < argc) model = argv[++i];
    else files.push_back(a);
  }
  if (files.empty()) files = {"data/language/commands.tsv", "data/language/commands_heldout.tsv"};
  std::shared_ptr<language::EntailmentScorer> scorer;
  language::SelectorOptions options;
  if (model.empty()) {
    scorer = std::make_shared<language::LexicalEntailment>(
        std::make_shared<const language::WordNet>(language::WordNet::DefaultDirectory()));
  } else {
    scorer = std::make_shared<language::NliEntailment>(model);
    options.hypothesis_template = "This example is {}.";
  }
  std::map<std::string, std::unique_ptr<language::ZeroShotSkillSelector>> selectors;
  for (const std::string& commands_path : files) {
  std::map<std::string, std::pair<int, int>> per_task;  // correct, total
  std::istringstream in(core::ReadFile(commands_path));
  std::string line;
  int correct = 0, total = 0;
  double seconds = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("task\t", 0) == 0) continue;
    std::istringstream fields(line);
    std::string task, expected, text;
    std::getline(fields, task, '\t');
    std::getline(fields, expected, '\t');
    std::getline(fields, text);
    if (!selectors.count(task)) {
      selectors[task] = std::make_unique<language::ZeroShotSkillSelector>(SkillsOfManifest("data/skills/" + task + ".yaml"), scorer, options);
    }
    language::Selection selection;
    seconds += bench::Seconds([&] { selection = selectors[task]->Select(text); });
    const std::string& chosen = selection.ranked.front().name;
    const bool ok = chosen == expected;
    correct += ok;
    ++total;
    per_task[task].first += ok;
    per_task[task].second += 1;
    if (!ok) {
      std::printf("miss  %-14s %-40s want %-20s got %s (%.2f; want %.2f)\n", task.c_str(), text.c_str(), expected.c_str(),
                  chosen.c_str(), selection.confidence,
                  [&] { for (auto& s : selection.ranked) if (s.name == expected) return s.score; return -1.0; }());
    }
  }
  for (const auto& [task, counts] : per_task) {
    std::printf("%-14s %3d / %3d  %.1f %%\n", task.c_str(), counts.first, counts.second, 100.0 * counts.first / counts.second);
  }
  std::printf("%s, backend %s: accuracy %d / %d = %.1f %% (goal >= 80 %%), %.2f ms per command\n", commands_path.c_str(), scorer->name().c_str(),
              correct, total, 100.0 * correct / std::max(total, 1), 1e3 * seconds / std::max(total, 1));
  }
  return 0;
}
