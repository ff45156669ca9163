#include "motion/map_inference.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/joint_names.h"
#include "motion/map_choice.h"

namespace csi::motion {
namespace {

// The words of a joint name: split at separators and case changes ("LeftUpLeg" -> left up leg,
// "lThigh" -> l thigh, "L_Hip" -> l hip, "thigh.R" -> thigh r), lower case.
std::vector<std::string> Words(const std::string& name) {
  std::string tail = name.substr(name.find_last_of(':') == std::string::npos ? 0 : name.find_last_of(':') + 1);
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (size_t i = 0; i < tail.size(); ++i) {
    const unsigned char c = tail[i];
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    const bool upper = std::isupper(c);
    const bool after_lower = i > 0 && std::islower(static_cast<unsigned char>(tail[i - 1]));
    const bool digit_change = !word.empty() && (std::isdigit(c) != 0) != (std::isdigit(static_cast<unsigned char>(word.back())) != 0);
    // An upper-case letter after a lower-case one starts a word; so does "L" before "Thigh" in
    // "LThigh" (an upper-case letter followed by upper then lower case).
    const bool upper_run_end = upper && i + 1 < tail.size() && i > 0 && std::isupper(static_cast<unsigned char>(tail[i - 1])) &&
                               std::islower(static_cast<unsigned char>(tail[i + 1]));
    if ((upper && after_lower) || upper_run_end || digit_change) flush();
    word += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

bool HasWord(const std::string& name, std::initializer_list<const char*> any) {
  for (const std::string& w : Words(name)) {
    for (const char* a : any) {
      if (w == a) return true;
    }
  }
  return false;
}

struct Tree {
  std::vector<std::vector<int>> children;
  std::vector<Eigen::Vector3d> position;  // rest pose, file units and axes
  std::vector<double> segment;            // |position - parent's position|
  std::vector<double> reach;              // longest chain of segments below the joint
  std::vector<int> depth;
};

Tree BuildTree(const mocap::Skeleton& skeleton, const std::vector<Eigen::Isometry3d>& rest) {
  Tree t;
  const int n = skeleton.size();
  t.children.resize(n);
  t.segment.assign(n, 0.0);
  t.reach.assign(n, 0.0);
  t.depth.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    t.position.push_back(rest[j].translation());
    const int p = skeleton.joints[j].parent;
    if (p >= 0) {
      t.children[p].push_back(j);
      t.segment[j] = (t.position[j] - t.position[p]).norm();
      t.depth[j] = t.depth[p] + 1;
    }
  }
  for (int j = n - 1; j >= 0; --j) {
    for (int c : t.children[j]) t.reach[j] = std::max(t.reach[j], t.segment[c] + t.reach[c]);
  }
  return t;
}

// Joints in j's subtree (j included).
int SubtreeSize(const Tree& t, int j) {
  int count = 1;
  for (int c : t.children[j]) count += SubtreeSize(t, c);
  return count;
}

// From j down the child with the longest reach to a leaf.
std::vector<int> LongestPath(const Tree& t, int j) {
  std::vector<int> path = {j};
  while (!t.children[path.back()].empty()) {
    const auto& kids = t.children[path.back()];
    path.push_back(*std::max_element(kids.begin(), kids.end(), [&](int a, int b) {
      return t.segment[a] + t.reach[a] < t.segment[b] + t.reach[b];
    }));
  }
  return path;
}

bool InSubtree(const mocap::Skeleton& s, int j, int root) {
  for (; j >= 0; j = s.joints[j].parent) {
    if (j == root) return true;
  }
  return false;
}

// Keypoint files hang every point off one root: there is no hierarchy to find limbs in.
void RefuseFlat(const Tree& t, const std::string& source, const std::string& hint) {
  if (t.depth.size() > 2 && *std::max_element(t.depth.begin(), t.depth.end()) <= 1) {
    throw core::FormatError("'" + source + "': every joint hangs off the root (a keypoint file): inference reads limbs from a joint hierarchy",
                            "use the file's shipped map (--map auto) or " + hint);
  }
}

// A limb pair: two siblings whose subtrees mirror each other (same joint count, reach within
// 15 %), each reaching at least a fifth of the skeleton's extent (legs, arms; not eyes or toes).
struct LimbPair {
  int parent, a, b;
};

std::vector<LimbPair> LimbPairs(const Tree& t, double extent) {
  std::vector<LimbPair> pairs;
  for (size_t p = 0; p < t.children.size(); ++p) {
    const auto& kids = t.children[p];
    for (size_t i = 0; i < kids.size(); ++i) {
      for (size_t k = i + 1; k < kids.size(); ++k) {
        const int a = kids[i], b = kids[k];
        const double ra = t.segment[a] + t.reach[a], rb = t.segment[b] + t.reach[b];
        if (SubtreeSize(t, a) != SubtreeSize(t, b) || std::min(ra, rb) < 0.2 * extent || std::abs(ra - rb) > 0.15 * std::max(ra, rb)) {
          continue;
        }
        // Limbs come in pairs: a third sibling of the same shape (a hand's fingers) is no pair.
        const bool third = std::any_of(kids.begin(), kids.end(), [&](int c) {
          return c != a && c != b && SubtreeSize(t, c) == SubtreeSize(t, a) &&
                 std::abs(t.segment[c] + t.reach[c] - ra) <= 0.15 * std::max(ra, rb);
        });
        if (!third) pairs.push_back({static_cast<int>(p), a, b});
      }
    }
  }
  return pairs;
}

// On a limb's path, the two consecutive long segments (thigh and shin, upper arm and forearm):
// the index i >= 1 of the first one's end joint, maximising seg[i] + seg[i + 1].
int LongSegments(const Tree& t, const std::vector<int>& path) {
  int best = -1;
  double longest = -1;
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    const double sum = t.segment[path[i]] + t.segment[path[i + 1]];
    if (sum > longest + 1e-12) longest = sum, best = static_cast<int>(i);
  }
  return best;
}

// On an arm's path, the elbow's index: the hand is the first joint named hand or wrist, else the
// first where the fingers branch, else the end of the two long segments (as for a leg). Collar
// bones are long in CMU's skeletons, so the segments alone may take the clavicle for the arm.
int ArmSplit(const Tree& t, const mocap::Skeleton& s, const std::vector<int>& path) {
  for (size_t k = 2; k < path.size(); ++k) {
    const std::string key = mocap::JointKey(s.joints[path[k]].name);
    if (key.find("hand") != std::string::npos || key.find("wrist") != std::string::npos) return static_cast<int>(k) - 1;
  }
  for (size_t k = 2; k < path.size(); ++k) {
    if (t.children[path[k]].size() >= 2) return static_cast<int>(k) - 1;
  }
  return LongSegments(t, path);
}

std::string AxisName(const Eigen::Vector3d& v) {
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return std::string(v[k] >= 0 ? "+" : "-") + "xyz"[k];
}

std::string Describe(const mocap::Skeleton& s, const std::vector<int>& path) {
  std::string out;
  for (int j : path) out += (out.empty() ? "" : " > ") + s.joints[j].name;
  return out;
}

// The side a chain's names vote for: +1 left, -1 right, 0 no names or a tie.
int NamedSide(const mocap::Skeleton& s, const std::vector<int>& path) {
  int votes = 0;
  for (int j : path) votes += SideFromName(s.joints[j].name);
  return votes > 0 ? 1 : votes < 0 ? -1 : 0;
}

// Which of a pair of limbs is the left one (a: pa, whose hip or shoulder is ja; b: pb, jb): the
// geometry, the hips' positions along `left` (zero: no geometry), else the names. A name that
// contradicts the geometry refuses the skeleton (swapped sides). `pose` names the pose the
// geometry was read in, `no_forward` why there is no geometry.
bool FirstIsLeft(const mocap::Skeleton& skeleton, const Tree& t, const std::vector<int>& pa, const std::vector<int>& pb, int ja, int jb,
                 const Eigen::Vector3d& left, const std::string& what, const std::string& pose, const std::string& no_forward,
                 const std::string& source, const std::string& hint, std::string* why) {
  const int named = NamedSide(skeleton, pa) - NamedSide(skeleton, pb);  // > 0: a is left by its names
  if (left.isZero()) {
    if (named == 0) {
      throw core::FormatError("'" + source + "': cannot tell the left " + what + " from the right: " + no_forward + " and no side in the names (" +
                                  skeleton.joints[pa.front()].name + ", " + skeleton.joints[pb.front()].name + ")",
                              hint);
    }
    *why = "side from the names";
    return named > 0;
  }
  // The hips' (shoulders') positions: the chains' first joints may sit at one point (CMU's
  // LHipJoint), and feet and hands cross the midline in a spin.
  const bool a_left = (t.position[ja] - t.position[jb]).dot(left) > 0;
  if (named != 0 && (named > 0) != a_left) {
    throw core::FormatError("'" + source + "': the names put " + skeleton.joints[(named > 0 ? pa : pb).front()].name + " on the left, " +
                                pose + " on the right: a skeleton with swapped sides",
                            "fix the names (or the pose) or write the map by hand");
  }
  *why = named != 0 ? "side from " + pose + ", as the names say" : "side from " + pose;
  return a_left;
}

std::string Shortest(double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

}  // namespace

int SideFromName(const std::string& name) {
  const std::vector<std::string> words = Words(name);
  for (const std::string& w : words) {
    if (w == "left" || w == "l") return 1;
    if (w == "right" || w == "r") return -1;
  }
  // All lower case, glued: "leftthigh", "rightupperarm".
  for (const std::string& w : words) {
    if (w.size() > 4 && w.compare(0, 4, "left") == 0) return 1;
    if (w.size() > 5 && w.compare(0, 5, "right") == 0) return -1;
  }
  // A side letter glued to a lower-case part word: "lthigh", "rfoot", "lhipjoint" (CMU's ASF).
  static const char* kParts[] = {"hip", "thigh", "upleg", "leg", "knee", "shin", "calf", "femur", "tibia", "foot", "ankle", "toe",
                                 "shoulder", "clavicle", "collar", "arm", "humerus", "elbow", "forearm", "radius", "wrist", "hand",
                                 "finger", "thumb", "eye", "heel", "ball", "lowerleg", "upperleg", "upperarm", "lowerarm"};
  for (const std::string& w : words) {
    for (const char* part : kParts) {
      const std::string p = part;
      if (w.size() > p.size() && w.compare(1, p.size(), p) == 0 && (w[0] == 'l' || w[0] == 'r')) return w[0] == 'l' ? 1 : -1;
      if (w.size() > p.size() && w.compare(0, p.size(), p) == 0 && w.size() == p.size() + 1 && (w.back() == 'l' || w.back() == 'r')) {
        return w.back() == 'l' ? 1 : -1;
      }
    }
  }
  return 0;
}

HumanChains FindHumanChains(const mocap::Clip& file_clip, const std::string& source) {
  const mocap::Skeleton& skeleton = file_clip.skeleton;
  const std::string hint = "write a map by hand (see data/maps/lafan1_h1.yaml) and pass it with --map";
  if (skeleton.size() < 5) {
    throw core::FormatError("'" + source + "': " + std::to_string(skeleton.size()) + " joints cannot hold two legs and a spine", hint);
  }
  std::vector<Eigen::Isometry3d> rest, first;
  mocap::RestPose(skeleton, &rest);
  if (file_clip.num_frames > 0) {
    mocap::GlobalPose(file_clip, 0, &first);
  } else {
    first = rest;
  }
  Tree t = BuildTree(skeleton, rest);
  RefuseFlat(t, source, hint);
  const double extent = t.reach[0];
  if (!(extent > 0)) throw core::FormatError("'" + source + "': every joint of the rest pose is at one point", hint);
  std::vector<LimbPair> pairs = LimbPairs(t, extent);
  if (pairs.empty()) {
    throw core::FormatError("'" + source + "': no two legs found: no pair of sibling chains mirrors the other and reaches a fifth of the "
                            "skeleton's size (" + std::to_string(skeleton.size()) + " joints)",
                            hint);
  }
  // Legs: the pair nearest the root; arms: a pair in the spine branch above it.
  std::sort(pairs.begin(), pairs.end(), [&](const LimbPair& x, const LimbPair& y) { return t.depth[x.parent] < t.depth[y.parent]; });
  const LimbPair legs = pairs.front();
  // The spine: the nearest branch off the legs' ancestry that is not a leg.
  int spine = -1, pelvis = legs.parent;
  for (int j = legs.parent; j >= 0 && spine < 0; j = skeleton.joints[j].parent) {
    for (int c : t.children[j]) {
      if (!InSubtree(skeleton, legs.a, c) && !InSubtree(skeleton, legs.b, c) && !InSubtree(skeleton, legs.parent, c) &&
          t.segment[c] + t.reach[c] > 0.2 * extent) {
        spine = c, pelvis = j;
        break;
      }
    }
  }
  if (spine < 0) throw core::FormatError("'" + source + "': two legs but no spine above them (" + skeleton.joints[legs.a].name + ", " + skeleton.joints[legs.b].name + ")", hint);
  const LimbPair* arms = nullptr;
  for (const LimbPair& p : pairs) {
    if (&p != &pairs.front() && InSubtree(skeleton, p.parent, spine) && (!arms || t.depth[p.parent] < t.depth[arms->parent])) arms = &p;
  }

  HumanChains out;
  out.pelvis = {pelvis, "the joint the legs (" + skeleton.joints[legs.a].name + ", " + skeleton.joints[legs.b].name +
                            ") and the spine (" + skeleton.joints[spine].name + ") branch from"};
  // The chest: the arms' branching joint; without arms the spine's top.
  const std::vector<int> spine_path = LongestPath(t, spine);
  if (arms) {
    out.chest = {arms->parent, "the joint the arms branch from"};
  } else {
    out.chest = {spine_path.size() > 1 ? spine_path[spine_path.size() - 2] : spine_path.back(), "the top of the spine (no arms found)"};
  }
  // The head: from the chest, the longest branch that holds no arm.
  int neck = -1;
  for (int c : t.children[out.chest.joint]) {
    if (arms && (c == arms->a || c == arms->b)) continue;
    if (neck < 0 || t.segment[c] + t.reach[c] > t.segment[neck] + t.reach[neck]) neck = c;
  }
  if (neck >= 0) {
    const std::vector<int> head_path = LongestPath(t, neck);
    int head = -1;
    for (int j : head_path) {  // the first so named: "Head" before "Head_end" / "EndSite_Head"
      if (head < 0 && HasWord(skeleton.joints[j].name, {"head"})) head = j;
    }
    std::string why = "named head";
    if (head < 0) {
      const bool end_site = mocap::JointKey(skeleton.joints[head_path.back()].name).size() >= 3 &&
                            mocap::JointKey(skeleton.joints[head_path.back()].name).compare(
                                mocap::JointKey(skeleton.joints[head_path.back()].name).size() - 3, 3, "end") == 0;
      head = end_site && head_path.size() > 1 ? head_path[head_path.size() - 2] : head_path.back();
      why = "the top of the neck chain";
    }
    out.head = {head, why + " (" + Describe(skeleton, head_path) + ")"};
  }

  // Up: from the feet to the chest in the rest pose. Forward: where the toes point. Left: up x forward.
  const std::vector<int> leg_path[2] = {LongestPath(t, legs.a), LongestPath(t, legs.b)};
  int split[2];
  for (int s = 0; s < 2; ++s) {
    split[s] = LongSegments(t, leg_path[s]);
    if (split[s] < 1) {
      throw core::FormatError("'" + source + "': the leg " + Describe(skeleton, leg_path[s]) + " has no thigh and shin (3 joints at least)", hint);
    }
  }
  // The pose the geometry is read in: frame 0 (how the clip stands), or the rest pose where it
  // stands the same way up (a T-pose: symmetric, toes straight).
  auto up_in = [&](const std::vector<Eigen::Isometry3d>& pose) {
    Eigen::Vector3d feet = Eigen::Vector3d::Zero();
    for (int s = 0; s < 2; ++s) feet += pose[leg_path[s][split[s] + 1]].translation() / 2;
    return Eigen::Vector3d(pose[out.chest.joint].translation() - feet);
  };
  Eigen::Vector3d up = up_in(first);
  if (!(up.norm() > 0)) throw core::FormatError("'" + source + "': the chest is at the feet in frame 0", hint);
  up.normalize();
  const Eigen::Vector3d rest_up = up_in(rest).normalized();
  const bool use_rest = rest_up.dot(up) > 0.9;
  const std::vector<Eigen::Isometry3d>& pose = use_rest ? rest : first;
  if (use_rest) up = rest_up;
  // A human stands: the chest above the feet, within 30 degrees of the file's up axis. A
  // quadruped's chest is ahead of its hind feet.
  if (up.cwiseAbs().maxCoeff() < std::cos(30 * M_PI / 180)) {
    throw core::FormatError("'" + source + "': the skeleton does not stand upright (its chest is " +
                                std::to_string(static_cast<int>(std::lround(std::acos(up.cwiseAbs().maxCoeff()) * 180 / M_PI))) +
                                " degrees off the nearest axis above its feet): not a human skeleton",
                            hint);
  }
  out.up_axis = AxisName(up);
  for (size_t j = 0; j < t.position.size(); ++j) t.position[j] = pose[j].translation();
  // A human's hands are above its feet; a quadruped's fore feet stand on the floor beside its
  // hind feet, and its chest may be near enough above them to pass for upright.
  if (arms) {
    const int hands[2] = {LongestPath(t, arms->a).back(), LongestPath(t, arms->b).back()};
    const Eigen::Vector3d feet = (t.position[leg_path[0].back()] + t.position[leg_path[1].back()]) / 2;
    const double chest_height = (t.position[out.chest.joint] - feet).dot(up);
    if (std::max((t.position[hands[0]] - feet).dot(up), (t.position[hands[1]] - feet).dot(up)) < 0.3 * chest_height) {
      throw core::FormatError("'" + source + "': the fore limbs' tips (" + skeleton.joints[hands[0]].name + ", " + skeleton.joints[hands[1]].name +
                                  ") stand at the feet's height: a quadruped, not a human skeleton",
                              "retarget it onto a quadruped robot (--robot aliengo), or " + hint);
    }
  }
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  for (int s = 0; s < 2; ++s) {
    const auto& path = leg_path[s];
    const int ankle = path[split[s] + 1];
    if (static_cast<size_t>(split[s] + 2) < path.size()) forward += t.position[path.back()] - t.position[ankle];
  }
  forward -= forward.dot(up) * up;
  const bool geometric = forward.norm() > 1e-3 * extent;
  const Eigen::Vector3d left = geometric ? up.cross(forward.normalized()) : Eigen::Vector3d::Zero();

  const std::string pose_name = use_rest ? "the rest pose" : "frame 0";
  auto side_of = [&](const std::vector<int>& pa, const std::vector<int>& pb, int ja, int jb, const std::string& what, std::string* why) {
    return FirstIsLeft(skeleton, t, pa, pb, ja, jb, left, what, pose_name + " (up " + out.up_axis + ", toes forward)", "no toes to give a forward",
                       source, hint, why);
  };
  std::string leg_side;
  const bool a_left = side_of(leg_path[0], leg_path[1], leg_path[0][split[0] - 1], leg_path[1][split[1] - 1], "leg", &leg_side);
  for (int s = 0; s < 2; ++s) {
    const int side = (s == 0) == a_left ? 0 : 1;
    const auto& p = leg_path[s];
    const int i = split[s];
    const std::string chain = Describe(skeleton, p);
    out.hip[side] = {p[i - 1], "start of the two long leg segments; " + leg_side + " (" + chain + ")"};
    out.knee[side] = {p[i], "between thigh and shin"};
    out.ankle[side] = {p[i + 1], "end of the shin"};
    if (static_cast<size_t>(i + 2) < p.size()) out.toe[side] = {p[i + 2], "the joint after the ankle"};
    if (static_cast<size_t>(i + 3) < p.size()) out.toe_end[side] = {p.back(), "the leg's tip"};
  }
  if (arms) {
    const std::vector<int> arm_path[2] = {LongestPath(t, arms->a), LongestPath(t, arms->b)};
    std::string arm_side;
    const int arm_split[2] = {ArmSplit(t, skeleton, arm_path[0]), ArmSplit(t, skeleton, arm_path[1])};
    const bool arm_a_left = arm_split[0] >= 1 && arm_split[1] >= 1 &&
                            side_of(arm_path[0], arm_path[1], arm_path[0][arm_split[0] - 1], arm_path[1][arm_split[1] - 1], "arm", &arm_side);
    for (int s = 0; s < 2; ++s) {
      const int side = (s == 0) == arm_a_left ? 0 : 1;
      const auto& p = arm_path[s];
      const int i = arm_split[s];
      if (arm_split[0] < 1 || arm_split[1] < 1) break;
      out.shoulder[side] = {p[i - 1], "start of the two long arm segments; " + arm_side + " (" + Describe(skeleton, p) + ")"};
      out.elbow[side] = {p[i], "between upper arm and forearm"};
      out.hand[side] = {p[i + 1], "end of the forearm"};
    }
  }
  return out;
}

QuadrupedChains FindQuadrupedChains(const mocap::Clip& file_clip, const std::string& source) {
  const mocap::Skeleton& skeleton = file_clip.skeleton;
  const std::string hint = "write a map by hand (see data/maps/zhang2018_dog_aliengo.yaml) and pass it with --map";
  if (skeleton.size() < 9) {
    throw core::FormatError("'" + source + "': " + std::to_string(skeleton.size()) + " joints cannot hold four legs and a spine", hint);
  }
  std::vector<Eigen::Isometry3d> rest;
  mocap::RestPose(skeleton, &rest);
  Tree t = BuildTree(skeleton, rest);
  RefuseFlat(t, source, hint);
  const double extent = t.reach[0];
  if (!(extent > 0)) throw core::FormatError("'" + source + "': every joint of the rest pose is at one point", hint);
  std::vector<LimbPair> pairs = LimbPairs(t, extent);
  std::sort(pairs.begin(), pairs.end(), [&](const LimbPair& x, const LimbPair& y) { return t.depth[x.parent] < t.depth[y.parent]; });
  if (pairs.empty()) {
    throw core::FormatError("'" + source + "': no four legs found: no pair of sibling chains mirrors the other and reaches a fifth of the "
                            "skeleton's size (" + std::to_string(skeleton.size()) + " joints)",
                            hint);
  }
  // Hind legs: the pair nearest the root (the hips carry the root in every rig we know); fore
  // legs: the longest other pair outside them (not ears, not toes).
  const LimbPair hind = pairs.front();
  auto limb_reach = [&](int j) { return t.segment[j] + t.reach[j]; };
  const LimbPair* fore = nullptr;
  for (size_t i = 1; i < pairs.size(); ++i) {
    const LimbPair& p = pairs[i];
    if (InSubtree(skeleton, p.parent, hind.a) || InSubtree(skeleton, p.parent, hind.b)) continue;
    if (!fore || limb_reach(p.a) > limb_reach(fore->a)) fore = &p;
  }
  if (!fore) {
    throw core::FormatError("'" + source + "': only two legs found (" + skeleton.joints[hind.a].name + ", " + skeleton.joints[hind.b].name +
                                "): a quadruped needs a second pair of mirrored chains",
                            hint);
  }
  QuadrupedChains out;
  out.pelvis = {hind.parent, "the joint the hind legs (" + skeleton.joints[hind.a].name + ", " + skeleton.joints[hind.b].name + ") branch from"};
  out.chest = {fore->parent, "the joint the fore legs (" + skeleton.joints[fore->a].name + ", " + skeleton.joints[fore->b].name + ") branch from"};
  // The neck: from the chest, the longest branch that is no fore leg and does not lead back to
  // the pelvis; without one the chest itself stands for it.
  int neck = -1;
  for (int c : t.children[out.chest.joint]) {
    if (c == fore->a || c == fore->b || InSubtree(skeleton, out.pelvis.joint, c)) continue;
    if (neck < 0 || limb_reach(c) > limb_reach(neck)) neck = c;
  }
  if (neck >= 0) {
    const std::vector<int> head_path = LongestPath(t, neck);
    out.neck = {neck, "the first joint of the chest's branch that is no leg (" + Describe(skeleton, head_path) + ")"};
    int head = -1;
    for (int j : head_path) {
      if (head < 0 && HasWord(skeleton.joints[j].name, {"head"})) head = j;
    }
    out.head = head >= 0 ? FoundJoint{head, "named head"} : FoundJoint{head_path.back(), "the tip of the neck chain"};
  } else {
    out.neck = {out.chest.joint, "the chest (no neck branches from it)"};
  }

  // Each leg down its longest chain to the tip. The hind hip: the first joint away from the
  // pelvis (a rig's hip joint may sit at the pelvis); the fore hip as many joints above its tip
  // as the hind hip is above its own (the fore leg's collar bone, the scapula, stays body).
  const std::vector<int> hind_path[2] = {LongestPath(t, hind.a), LongestPath(t, hind.b)};
  const std::vector<int> fore_path[2] = {LongestPath(t, fore->a), LongestPath(t, fore->b)};
  int hind_hip[2], fore_hip[2];
  for (int s = 0; s < 2; ++s) {
    const auto& p = hind_path[s];
    int i = 0;
    while (i + 2 < static_cast<int>(p.size()) && (t.position[p[i]] - t.position[hind.parent]).norm() < 0.02 * extent) ++i;
    if (p.size() - i < 3) {
      throw core::FormatError("'" + source + "': the hind leg " + Describe(skeleton, p) + " has no thigh and shin (3 joints at least)", hint);
    }
    hind_hip[s] = i;
  }
  const int below_hip = static_cast<int>(hind_path[0].size()) - 1 - hind_hip[0];
  for (int s = 0; s < 2; ++s) {
    const auto& p = fore_path[s];
    if (p.size() < 3) {
      throw core::FormatError("'" + source + "': the fore leg " + Describe(skeleton, p) + " has no upper and lower leg (3 joints at least)", hint);
    }
    fore_hip[s] = std::max(0, static_cast<int>(p.size()) - 1 - below_hip);
  }

  // Up: gravity, the normal of the floor under the four feet (in each frame the plane through
  // the hind feet's line and the line from the hind to the fore feet; a lifted foot tilts it one
  // way, then the other), towards the spine, averaged over the clip. The sides are read in the
  // frame where the dog stands tallest (the least of its pelvis' height above the hind feet and
  // its chest's above the fore feet): clips begin sitting or lying.
  auto pose_at = [&](int f) {
    std::vector<Eigen::Isometry3d> pose;
    mocap::GlobalPose(file_clip, f, &pose);
    return pose;
  };
  auto point = [](const std::vector<Eigen::Isometry3d>& pose, int j) { return Eigen::Vector3d(pose[j].translation()); };
  auto feet_of = [&](const std::vector<Eigen::Isometry3d>& pose, const std::vector<int>* legs) {
    return Eigen::Vector3d((point(pose, legs[0].back()) + point(pose, legs[1].back())) / 2);
  };
  std::vector<int> frames;
  const int samples = std::min(file_clip.num_frames, 300);
  for (int k = 0; k < samples; ++k) frames.push_back(static_cast<int>(static_cast<long>(k) * file_clip.num_frames / samples));
  if (frames.empty()) {
    throw core::FormatError("'" + source + "': no frames: a quadruped's sides are read from how it stands", hint);
  }
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (int f : frames) {
    const auto pose = pose_at(f);
    const Eigen::Vector3d hind_mid = feet_of(pose, hind_path), fore_mid = feet_of(pose, fore_path);
    Eigen::Vector3d normal = (fore_mid - hind_mid).cross(point(pose, hind_path[0].back()) - point(pose, hind_path[1].back()));
    const Eigen::Vector3d body = (point(pose, out.pelvis.joint) + point(pose, out.chest.joint)) / 2 - (hind_mid + fore_mid) / 2;
    if (normal.dot(body) < 0) normal = -normal;
    if (normal.norm() > 0) up += normal.normalized();
  }
  if (!(up.norm() > 1e-9)) throw core::FormatError("'" + source + "': the four feet are on one line in every frame", hint);
  up.normalize();
  // A quadruped's fore legs hang down to that floor; a human's arms lie along it (its "floor"
  // through hands and feet stands upright). Measured over the clip, the mean angle of shoulder
  // to tip from straight down: 20-39 degrees in the 13 dog clips of ../shared/data (a sitting
  // dog's hind legs fold, its fore legs stay), 49 degrees or more in its 20 human ones.
  double hang = 0;  // the mean cosine
  for (int f : frames) {
    const auto pose = pose_at(f);
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d leg = point(pose, fore_path[s].back()) - point(pose, fore_path[s].front());
      if (leg.norm() > 0) hang -= leg.normalized().dot(up) / (2.0 * frames.size());
    }
  }
  if (hang < std::cos(45 * M_PI / 180)) {
    throw core::FormatError("'" + source + "': the fore legs (" + skeleton.joints[fore->a].name + ", " + skeleton.joints[fore->b].name +
                                ") do not hang down to the floor under the four feet (" +
                                std::to_string(static_cast<int>(std::lround(std::acos(std::clamp(hang, -1.0, 1.0)) * 180 / M_PI))) +
                                " degrees off down on average, 45 at most): not a quadruped",
                            hint);
  }
  int stand = frames.front();
  double tallest = -1e300;
  for (int f : frames) {
    const auto pose = pose_at(f);
    const double score = std::min((point(pose, out.pelvis.joint) - feet_of(pose, hind_path)).dot(up),
                                  (point(pose, out.chest.joint) - feet_of(pose, fore_path)).dot(up));
    if (score > tallest) tallest = score, stand = f;
  }
  const std::vector<Eigen::Isometry3d> pose = pose_at(stand);
  const Eigen::Vector3d hind_feet = feet_of(pose, hind_path), fore_feet = feet_of(pose, fore_path);
  for (size_t j = 0; j < t.position.size(); ++j) t.position[j] = pose[j].translation();
  out.up_axis = AxisName(up);
  const std::string pose_name = "frame " + std::to_string(stand) + ", where it stands tallest";
  // A quadruped stands (or sits, or lies) on four feet at one height; a human's "fore feet" are
  // hands well above its feet. Forward: from the pelvis to the chest and from the hind feet to
  // the fore feet, level (a sitting dog's spine rises steeply).
  const double leg = t.reach[hind_path[0].front()] + t.segment[hind_path[0].front()];
  if (std::abs((fore_feet - hind_feet).dot(up)) > 0.3 * leg) {
    throw core::FormatError("'" + source + "': in " + pose_name + " the fore feet (" + skeleton.joints[fore_path[0].back()].name + ", " +
                                skeleton.joints[fore_path[1].back()].name + ") are " +
                                std::to_string(static_cast<int>(std::lround(100 * (fore_feet - hind_feet).dot(up) / leg))) +
                                " % of a hind leg above the hind feet: not a quadruped on four legs",
                            hint);
  }
  Eigen::Vector3d forward = t.position[out.chest.joint] - t.position[out.pelvis.joint] + fore_feet - hind_feet;
  forward -= forward.dot(up) * up;
  if (!(forward.norm() > 1e-3 * extent)) {
    throw core::FormatError("'" + source + "': in " + pose_name + " the chest and fore feet are not ahead of the pelvis and hind feet: no forward to tell the sides by",
                            hint);
  }
  const Eigen::Vector3d left = up.cross(forward.normalized());
  const std::string frame = pose_name + " (up " + out.up_axis + ", the chest ahead)";
  std::string hind_side, fore_side;
  const bool hind_a_left = FirstIsLeft(skeleton, t, hind_path[0], hind_path[1], hind_path[0][hind_hip[0]], hind_path[1][hind_hip[1]], left,
                                       "hind leg", frame, "", source, hint, &hind_side);
  const bool fore_a_left = FirstIsLeft(skeleton, t, fore_path[0], fore_path[1], fore_path[0][fore_hip[0]], fore_path[1][fore_hip[1]], left,
                                       "fore leg", frame, "", source, hint, &fore_side);
  for (int s = 0; s < 2; ++s) {
    const int hs = (s == 0) == hind_a_left ? 0 : 1, fs = (s == 0) == fore_a_left ? 0 : 1;
    const auto& h = hind_path[s];
    const auto& f = fore_path[s];
    out.hind_hip[hs] = {h[hind_hip[s]], "the hind leg's first joint away from the pelvis; " + hind_side + " (" + Describe(skeleton, h) + ")"};
    out.hind_toe[hs] = {h.back(), "the hind leg's tip"};
    out.fore_hip[fs] = {f[fore_hip[s]], std::to_string(below_hip) + " joints above the fore leg's tip, as the hind hip is above its own; " +
                                            fore_side + " (" + Describe(skeleton, f) + ")"};
    out.fore_toe[fs] = {f.back(), "the fore leg's tip"};
  }
  return out;
}

SkeletonMap InferHumanMap(const HumanChains& chains, const mocap::Skeleton& skeleton, const SkeletonMap& template_map,
                          std::vector<std::pair<std::string, std::string>>* evidence) {
  // The template's LAFAN1 names and the role each plays.
  static const std::map<std::string, std::pair<FoundJoint HumanChains::*, int>> kSingle = {
      {"Hips", {&HumanChains::pelvis, 0}}, {"Spine2", {&HumanChains::chest, 0}}, {"Head", {&HumanChains::head, 0}}};
  static const std::map<std::string, std::pair<FoundJoint (HumanChains::*)[2], int>> kSided = {
      {"LeftUpLeg", {&HumanChains::hip, 0}},       {"RightUpLeg", {&HumanChains::hip, 1}},
      {"LeftLeg", {&HumanChains::knee, 0}},        {"RightLeg", {&HumanChains::knee, 1}},
      {"LeftFoot", {&HumanChains::ankle, 0}},      {"RightFoot", {&HumanChains::ankle, 1}},
      {"LeftToe", {&HumanChains::toe, 0}},         {"RightToe", {&HumanChains::toe, 1}},
      {"LeftToe_end", {&HumanChains::toe_end, 0}}, {"RightToe_end", {&HumanChains::toe_end, 1}},
      {"LeftArm", {&HumanChains::shoulder, 0}},    {"RightArm", {&HumanChains::shoulder, 1}},
      {"LeftForeArm", {&HumanChains::elbow, 0}},   {"RightForeArm", {&HumanChains::elbow, 1}},
      {"LeftHand", {&HumanChains::hand, 0}},       {"RightHand", {&HumanChains::hand, 1}}};
  auto found = [&](const std::string& name) -> const FoundJoint* {
    if (auto it = kSingle.find(name); it != kSingle.end()) return &(chains.*(it->second.first));
    if (auto it = kSided.find(name); it != kSided.end()) return &(chains.*(it->second.first))[it->second.second];
    throw core::FormatError("template map '" + template_map.path + "' names '" + name + "', which is no role inference knows",
                            "inference templates use LAFAN1's joint names (data/maps/lafan1_*.yaml)");
  };
  std::vector<std::pair<std::string, std::string>> used;
  auto map_name = [&](const std::string& name) -> std::string {
    const FoundJoint* f = found(name);
    if (f->joint < 0) return "";
    const std::string joint = skeleton.joints[f->joint].name;
    if (std::none_of(used.begin(), used.end(), [&](const auto& u) { return u.first == joint; })) {
      used.emplace_back(joint, "as " + name + ": " + f->evidence);
    }
    return joint;
  };
  auto required = [&](const std::string& name) {
    std::string joint = map_name(name);
    if (joint.empty()) throw core::FormatError("the skeleton has no joint for " + name + " (needed by the map's root and scale)");
    return joint;
  };
  SkeletonMap map = template_map;
  map.name = "inferred_" + template_map.robot;
  map.family = "inferred";
  map.path = "(inferred from the skeleton)";
  for (auto& j : map.root_position) j = required(j);
  for (auto& [l, r] : map.root_left) l = required(l), r = required(r);
  map.root_up.first = required(map.root_up.first);
  std::string top = map_name(map.root_up.second);
  map.root_up.second = top.empty() ? required("Head") : top;
  for (auto& j : map.scale_source) j = required(j);
  std::vector<Keypoint> keypoints;
  std::vector<std::string> dropped;
  for (Keypoint k : template_map.keypoints) {
    const std::string template_source = k.source;
    k.source = map_name(k.source);
    if (!k.parent.empty()) {
      const std::string parent = map_name(k.parent);
      const bool kept = std::any_of(keypoints.begin(), keypoints.end(), [&](const Keypoint& e) { return e.source == parent; });
      k.parent = kept ? parent : std::string("!");
    }
    if (k.source.empty() || k.parent == "!") {
      dropped.push_back(template_source);
      continue;
    }
    keypoints.push_back(k);
  }
  map.keypoints = keypoints;
  std::vector<std::string> floor;
  for (const std::string& j : template_map.floor_joints) {
    std::string joint = map_name(j);
    // A foot without a toe tip stands on its toe, a foot without a toe on its ankle.
    if (joint.empty() && j.size() > 4 && j.compare(j.size() - 4, 4, "_end") == 0) joint = map_name(j.substr(0, j.size() - 4));
    if (joint.empty() && j.find("Toe") != std::string::npos) joint = map_name(j.substr(0, j.find("Toe")) + "Foot");
    if (!joint.empty() && std::find(floor.begin(), floor.end(), joint) == floor.end()) floor.push_back(joint);
  }
  map.floor_joints = floor;
  std::vector<std::pair<std::string, std::string>> feet;
  for (const auto& [ankle, toe] : template_map.feet) {
    const std::string a = map_name(ankle), t = map_name(toe);
    if (!a.empty() && !t.empty()) feet.emplace_back(a, t);
  }
  map.feet = feet;
  if (evidence) {
    *evidence = used;
    for (const std::string& d : dropped) evidence->emplace_back("", "dropped the template's keypoint on " + d + ": the skeleton has no such joint");
  }
  return map;
}

SkeletonMap InferQuadrupedMap(const QuadrupedChains& chains, const mocap::Skeleton& skeleton, const SkeletonMap& template_map,
                              std::vector<std::pair<std::string, std::string>>* evidence) {
  // The template's Zhang et al. 2018 names and the role each plays.
  static const std::map<std::string, FoundJoint QuadrupedChains::*> kSingle = {{"Hips", &QuadrupedChains::pelvis},
                                                                              {"Neck", &QuadrupedChains::neck}};
  static const std::map<std::string, std::pair<FoundJoint (QuadrupedChains::*)[2], int>> kSided = {
      {"LeftUpLeg", {&QuadrupedChains::hind_hip, 0}},        {"RightUpLeg", {&QuadrupedChains::hind_hip, 1}},
      {"EndSite_LeftFoot", {&QuadrupedChains::hind_toe, 0}}, {"EndSite_RightFoot", {&QuadrupedChains::hind_toe, 1}},
      {"LeftArm", {&QuadrupedChains::fore_hip, 0}},          {"RightArm", {&QuadrupedChains::fore_hip, 1}},
      {"EndSite_LeftHand", {&QuadrupedChains::fore_toe, 0}}, {"EndSite_RightHand", {&QuadrupedChains::fore_toe, 1}}};
  std::vector<std::pair<std::string, std::string>> used;
  auto map_name = [&](const std::string& name) -> std::string {
    const FoundJoint* f = nullptr;
    if (auto it = kSingle.find(name); it != kSingle.end()) f = &(chains.*(it->second));
    if (auto it = kSided.find(name); it != kSided.end()) f = &(chains.*(it->second.first))[it->second.second];
    if (!f) {
      throw core::FormatError("template map '" + template_map.path + "' names '" + name + "', which is no role inference knows",
                              "quadruped inference templates use Zhang et al. 2018's joint names (data/maps/zhang2018_dog_*.yaml)");
    }
    const std::string joint = skeleton.joints[f->joint].name;
    if (std::none_of(used.begin(), used.end(), [&](const auto& u) { return u.first == joint; })) {
      used.emplace_back(joint, "as " + name + ": " + f->evidence);
    }
    return joint;
  };
  SkeletonMap map = template_map;
  map.name = "inferred_" + template_map.robot;
  map.family = "inferred";
  map.path = "(inferred from the skeleton)";
  map.import.units_m = 0;  // the template's pinned axes are its family's; this skeleton's come from its data
  map.import.up_axis.clear();
  map.import.forward_axis.clear();
  for (auto& j : map.root_position) j = map_name(j);
  for (auto& [l, r] : map.root_left) l = map_name(l), r = map_name(r);
  map.root_forward = {map_name(map.root_forward.first), map_name(map.root_forward.second)};
  for (auto& j : map.scale_source) j = map_name(j);
  for (Leg& leg : map.legs) leg.source_toe = map_name(leg.source_toe), leg.source_hip = map_name(leg.source_hip);
  for (auto& j : map.floor_joints) j = map_name(j);
  if (evidence) *evidence = used;
  return map;
}

SkeletonMap InferenceTemplate(const std::string& robot) {
  std::vector<SkeletonMap> shipped;
  for (const std::string& path : ShippedMapPaths()) shipped.push_back(LoadSkeletonMap(path));
  for (const char* family : {"lafan1", "zhang2018_dog"}) {
    for (const SkeletonMap& map : shipped) {
      if (map.robot == robot && map.family == family) return map;
    }
  }
  throw core::FormatError("robot '" + robot + "' has no template for map inference (a shipped lafan1_" + robot + ".yaml or zhang2018_dog_" +
                              robot + ".yaml)",
                          "write the map by hand and pass it with --map");
}

SkeletonMap InferMap(const mocap::Clip& file_clip, const std::string& robot, const std::string& source,
                     std::vector<std::pair<std::string, std::string>>* evidence) {
  const SkeletonMap template_map = InferenceTemplate(robot);
  if (template_map.method == "quadruped") {
    return InferQuadrupedMap(FindQuadrupedChains(file_clip, source), file_clip.skeleton, template_map, evidence);
  }
  return InferHumanMap(FindHumanChains(file_clip, source), file_clip.skeleton, template_map, evidence);
}

void WriteSkeletonMap(const SkeletonMap& map, const std::string& path, const std::vector<std::pair<std::string, std::string>>& comments) {
  auto q = [](const std::string& s) { return nlohmann::json(s).dump(); };
  auto list = [&](const std::vector<std::string>& names) {
    std::string out = "[";
    for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + q(names[i]);
    return out + "]";
  };
  auto vec = [](const Eigen::Vector3d& v) { return "[" + Shortest(v.x()) + ", " + Shortest(v.y()) + ", " + Shortest(v.z()) + "]"; };
  auto why = [&](const std::string& joint) {
    for (const auto& [j, text] : comments) {
      if (j == joint) return "   # " + text;
    }
    return std::string();
  };
  std::ostringstream out;
  out << "# Skeleton map " << map.name << " (" << map.path << "), written by csi-retarget --write_map: review it, edit it,\n"
      << "# pass it back with --map. Each keypoint's (leg's) comment says why its source joint was chosen.\n";
  for (const auto& [joint, text] : comments) {
    if (joint.empty()) out << "# " << text << "\n";
  }
  out << "name: " << q(map.name) << "\nrobot: " << q(map.robot) << "\nmethod: " << map.method << "\nsource:\n  skeleton: " << q(map.family)
      << "\n";
  if (map.import.units_m > 0) out << "  units_m: " << Shortest(map.import.units_m) << "\n";
  if (!map.import.up_axis.empty()) out << "  up_axis: " << q(map.import.up_axis) << "\n";
  if (!map.import.forward_axis.empty()) out << "  forward_axis: " << q(map.import.forward_axis) << "\n";
  out << "  amc_fps: " << Shortest(map.import.amc_fps) << "\nroot:\n  position: " << list(map.root_position) << "\n  left: [";
  for (size_t i = 0; i < map.root_left.size(); ++i) out << (i ? ", " : "") << list({map.root_left[i].first, map.root_left[i].second});
  out << "]\n";
  if (!map.root_up.first.empty()) out << "  up: " << list({map.root_up.first, map.root_up.second}) << "\n";
  if (!map.root_forward.first.empty()) out << "  forward: " << list({map.root_forward.first, map.root_forward.second}) << "\n";
  out << "  offset: " << vec(map.root_offset) << "\n";
  if (map.scale > 0) {
    out << "scale: " << Shortest(map.scale) << "\n";
  } else {
    out << "scale:\n  source: " << list(map.scale_source) << "\n  robot: " << list(map.scale_robot) << "\n";
  }
  if (!map.keypoints.empty()) out << "keypoints:\n";
  for (const Keypoint& k : map.keypoints) {
    out << "  - {link: " << q(k.link) << ", offset: " << vec(k.offset_in_link) << ", source: " << q(k.source);
    if (!k.parent.empty()) out << ", parent: " << q(k.parent);
    out << ", weight: " << Shortest(k.weight) << "}" << why(k.source) << "\n";
  }
  if (!map.legs.empty()) out << "legs:\n";
  for (const Leg& leg : map.legs) {
    out << "  - {toe_link: " << q(leg.toe_link) << ", hip_link: " << q(leg.hip_link) << ", source_toe: " << q(leg.source_toe)
        << ", source_hip: " << q(leg.source_hip) << "}" << why(leg.source_hip) << "\n";
  }
  out << "floor_joints: " << list(map.floor_joints) << "\n";
  if (!map.feet.empty()) {
    out << "feet: [";
    for (size_t i = 0; i < map.feet.size(); ++i) out << (i ? ", " : "") << list({map.feet[i].first, map.feet[i].second});
    out << "]\n";
  }
  core::WriteFileAtomically(path, out.str());
}

}  // namespace csi::motion
