#include "skills/cmu_index.h"

#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::skills {
namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

CmuIndex CmuIndex::Load(const std::string& path) {
  std::istringstream in(core::ReadFile(path));
  std::string line;
  if (!std::getline(in, line)) throw core::FormatError(path + ": empty CMU index");
  std::vector<std::string> header = SplitCsvLine(line);
  if (header.size() < 3 || header[0] != "Subject" || header[2] != "Motion Description") {
    throw core::FormatError(path + ": not the CMU index (expected columns Subject, Trial #, Motion Description)");
  }
  CmuIndex index;
  while (std::getline(in, line)) {
    std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() < 3 || f[0].empty() || f[1].empty()) continue;
    index.descriptions_[{std::atoi(f[0].c_str()), std::atoi(f[1].c_str())}] = f[2];
  }
  return index;
}

std::string CmuIndex::DescriptionForFile(const std::string& path) const {
  static const std::regex kTrial(R"(^0*(\d+)_0*(\d+)(_.*)?$)");
  std::smatch m;
  std::string stem = std::filesystem::path(path).stem().string();
  if (!std::regex_match(stem, m, kTrial)) return "";
  auto it = descriptions_.find({std::stoi(m[1]), std::stoi(m[2])});
  return it == descriptions_.end() ? "" : it->second;
}

}  // namespace csi::skills
