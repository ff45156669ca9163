#include "mocap/joint_names.h"

#include <cctype>

namespace csi::mocap {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

bool EndsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  }
  return true;
}

// "Character1_Hips" -> "Hips": MotionBuilder's HumanIK characters prefix every joint.
std::string WithoutCharacterPrefix(const std::string& name) {
  if (!StartsWith(name, "Character")) return name;
  size_t i = 9;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  return i < name.size() && name[i] == '_' && i + 1 < name.size() ? name.substr(i + 1) : name;
}

}  // namespace

std::string JointKey(const std::string& name) {
  // The end-site prefix first: a reader names it before the exporter's namespace
  // (EndSite_mixamorig:Head, EndSite_Character1_LeftToe).
  std::string base = name;
  bool end_site = false;
  for (const char* prefix : {"EndSite_", "End Site ", "EndSite", "End_"}) {
    if (StartsWith(base, prefix) && base.size() > std::string(prefix).size()) {
      base = base.substr(std::string(prefix).size());
      end_site = true;
      break;
    }
  }
  if (base.rfind(':') != std::string::npos) base = base.substr(base.rfind(':') + 1);
  base = WithoutCharacterPrefix(base);
  if (!end_site) {
    for (const char* suffix : {"_end", "_endsite", "end site", "_nub"}) {
      if (EndsWithNoCase(base, suffix) && base.size() > std::string(suffix).size()) {
        base = base.substr(0, base.size() - std::string(suffix).size());
        end_site = true;
        break;
      }
    }
  }
  std::string key;
  for (char c : base) {
    if (std::isalnum(static_cast<unsigned char>(c))) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return end_site ? key + "end" : key;
}

int FindJoint(const Skeleton& skeleton, const std::string& name) {
  int exact = skeleton.Find(name);
  if (exact >= 0) return exact;
  const std::string key = JointKey(name);
  int found = -1;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (JointKey(skeleton.joints[j].name) != key) continue;
    if (found >= 0) return -1;  // ambiguous
    found = j;
  }
  return found;
}

}  // namespace csi::mocap
