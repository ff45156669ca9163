#include "language/skill_selector.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace csi::language {

nlohmann::json Selection::ToJson() const {
  nlohmann::json out;
  out["best"] = best >= 0 ? nlohmann::json(ranked.front().name) : nlohmann::json(nullptr);
  out["selected"] = selected;
  out["confidence"] = confidence;
  out["confident"] = confident;
  out["ranked"] = nlohmann::json::array();
  for (const SkillScore& s : ranked) out["ranked"].push_back({{"label", s.label}, {"name", s.name}, {"score", s.score}, {"caption", s.caption}});
  return out;
}

ZeroShotSkillSelector::ZeroShotSkillSelector(std::vector<SkillCaptions> skills, std::shared_ptr<EntailmentScorer> scorer,
                                             SelectorOptions options)
    : skills_(std::move(skills)), scorer_(std::move(scorer)), options_(std::move(options)) {
  if (skills_.empty()) throw core::UsageError("no skills to choose from");
  if (options_.fallback < -1 || options_.fallback >= static_cast<int>(skills_.size())) {
    throw core::UsageError("fallback label " + std::to_string(options_.fallback) + " is not a skill index (0.." +
                           std::to_string(skills_.size() - 1) + ")");
  }
  const size_t slot = options_.hypothesis_template.find("{}");
  if (slot == std::string::npos) {
    throw core::UsageError("hypothesis template '" + options_.hypothesis_template + "' has no {} for the caption");
  }
  for (size_t k = 0; k < skills_.size(); ++k) {
    std::vector<std::string> texts = skills_[k].captions;
    std::string name = skills_[k].name;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    if (std::find(texts.begin(), texts.end(), name) == texts.end()) texts.push_back(name);
    for (const std::string& caption : texts) {
      std::string h = options_.hypothesis_template;
      h.replace(slot, 2, caption);
      hypotheses_.push_back(h);
      hypothesis_skill_.push_back(static_cast<int>(k));
      hypothesis_caption_.push_back(caption);
    }
  }
}

Selection ZeroShotSkillSelector::Select(const std::string& text, int current) const {
  const std::vector<double> scores = scorer_->Score(text, hypotheses_);
  Selection out;
  out.ranked.resize(skills_.size());
  for (size_t k = 0; k < skills_.size(); ++k) out.ranked[k] = {static_cast<int>(k), skills_[k].name, "", -1.0};
  for (size_t h = 0; h < hypotheses_.size(); ++h) {
    SkillScore& s = out.ranked[hypothesis_skill_[h]];
    if (scores[h] > s.score) {
      s.score = scores[h];
      s.caption = hypothesis_caption_[h];
    }
  }
  // Best first; ties keep label order so a selection is reproducible.
  std::stable_sort(out.ranked.begin(), out.ranked.end(), [](const SkillScore& a, const SkillScore& b) { return a.score > b.score; });
  out.best = out.ranked.front().label;
  out.confidence = out.ranked.front().score;
  out.confident = out.confidence >= options_.threshold;
  if (out.confident) out.selected = out.best;
  else if (current >= 0) out.selected = current;
  else if (options_.fallback >= 0) out.selected = options_.fallback;
  else out.selected = out.best;
  return out;
}

}  // namespace csi::language
