// Zero-shot skill selection from free text (the paper's language-directed control): the text is
// the premise, every caption of every skill a hypothesis; the skill of the most entailed caption
// is chosen. Below a confidence threshold the current skill (or a configured fallback) stays.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formats/skill_labels.h"
#include "language/entailment.h"

namespace csi::language {

// The skills to choose among: each label with its captions (the name itself is scored too),
// as a dataset names them (formats::SkillsOfDataset).
using formats::SkillCaptions;

struct SelectorOptions {
  double threshold = 0.0;               // confidence below this keeps the current skill / the fallback
  int fallback = -1;                    // label used when unsure and no skill is current (-1: the best anyway)
  std::string hypothesis_template = "{}";  // "{}" is replaced by the caption
};

struct SkillScore {
  int label = 0;
  std::string name, caption;  // the caption that scored best
  double score = 0;
};

struct Selection {
  std::vector<SkillScore> ranked;  // every skill, best first
  int best = -1;                   // the top-ranked label
  double confidence = 0;           // its score
  int selected = -1;               // the label to command
  bool confident = false;          // confidence >= threshold
  nlohmann::json ToJson() const;
};

class ZeroShotSkillSelector {
 public:
  ZeroShotSkillSelector(std::vector<SkillCaptions> skills, std::shared_ptr<EntailmentScorer> scorer,
                        SelectorOptions options = {});
  // `current` is the skill being performed (-1: none yet).
  Selection Select(const std::string& text, int current = -1) const;
  const std::vector<SkillCaptions>& skills() const { return skills_; }

 private:
  std::vector<SkillCaptions> skills_;
  std::shared_ptr<EntailmentScorer> scorer_;
  SelectorOptions options_;
  std::vector<std::string> hypotheses_;  // every caption through the template
  std::vector<int> hypothesis_skill_;
  std::vector<std::string> hypothesis_caption_;
};

}  // namespace csi::language
