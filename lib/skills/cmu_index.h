// The CMU mocap database listing (cmu_index.csv: subject, trial, description, ...), used to
// suggest captions for clips named by CMU subject and trial.
#pragma once

#include <map>
#include <string>
#include <utility>

namespace csi::skills {

class CmuIndex {
 public:
  // Parses the CSV (quoted fields); FormatError on a malformed header.
  static CmuIndex Load(const std::string& path);
  // "02_01", "131_03", "07_01_cmu", "002_01" -> the description, or "" when unknown.
  std::string DescriptionForFile(const std::string& path) const;
  size_t size() const { return descriptions_.size(); }

 private:
  std::map<std::pair<int, int>, std::string> descriptions_;
};

}  // namespace csi::skills
