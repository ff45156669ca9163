// The skills a dataset artifact names, with their captions (meta "labels": [{name, captions}],
// as csi-label writes them): what language-directed control chooses among and what csi-export's
// deploy config lists.
#pragma once

#include <string>
#include <vector>

namespace csi::formats {

class Artifact;

struct SkillCaptions {
  std::string name;                   // the label, e.g. "Walk Forward"
  std::vector<std::string> captions;  // its captions, possibly none
};

// In label order; FormatError when the dataset names no labels.
std::vector<SkillCaptions> SkillsOfDataset(const Artifact& dataset);

}  // namespace csi::formats
