#include "formats/skill_labels.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "formats/artifact.h"

namespace csi::formats {

std::vector<SkillCaptions> SkillsOfDataset(const Artifact& dataset) {
  std::vector<SkillCaptions> skills;
  const nlohmann::json& labels = dataset.meta().value("labels", nlohmann::json::array());
  for (const auto& label : labels) {
    SkillCaptions s;
    s.name = label.value("name", std::string());
    for (const auto& c : label.value("captions", nlohmann::json::array())) s.captions.push_back(c.get<std::string>());
    skills.push_back(std::move(s));
  }
  if (skills.empty()) {
    throw core::FormatError(dataset.source() + ": the dataset names no labels", "build it with csi-label from a manifest with labels");
  }
  return skills;
}

}  // namespace csi::formats
