#include "motion/source_frame.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "mocap/joint_names.h"

namespace csi::motion {
namespace {

using Poses = std::vector<std::vector<Eigen::Isometry3d>>;

Eigen::Vector3d Position(const std::vector<Eigen::Isometry3d>& pose, int j) { return pose[j].translation(); }

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

// The signed axis nearest `v`, skipping `exclude` (an axis index, or -1).
std::string NearestAxis(const Eigen::Vector3d& v, int exclude) {
  int best = -1;
  for (int i = 0; i < 3; ++i) {
    if (i != exclude && (best < 0 || std::abs(v[i]) > std::abs(v[best]))) best = i;
  }
  return std::string(v[best] < 0 ? "-" : "+") + static_cast<char>('x' + best);
}

struct Directions {
  Eigen::Vector3d up = Eigen::Vector3d::Zero(), forward = Eigen::Vector3d::Zero();
};

// Up and forward of one pose: humanoids up the spine (root.up) with forward = left x up;
// quadrupeds up from the toes to the hips, forward along root.forward (rear to front).
Directions PoseDirections(const std::vector<Eigen::Isometry3d>& pose, const mocap::Clip& clip, const SkeletonMap& map) {
  Directions d;
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  for (const auto& [l, r] : map.root_left) {
    left += Position(pose, MappedSourceJoint(clip, map, l)) - Position(pose, MappedSourceJoint(clip, map, r));
  }
  if (map.method == "humanoid") {
    d.up = Position(pose, MappedSourceJoint(clip, map, map.root_up.second)) -
           Position(pose, MappedSourceJoint(clip, map, map.root_up.first));
    d.forward = left.cross(d.up);
  } else {
    Eigen::Vector3d hips = Eigen::Vector3d::Zero(), toes = Eigen::Vector3d::Zero();
    for (const auto& leg : map.legs) {
      hips += Position(pose, MappedSourceJoint(clip, map, leg.source_hip));
      toes += Position(pose, MappedSourceJoint(clip, map, leg.source_toe));
    }
    d.up = hips - toes;
    d.forward = Position(pose, MappedSourceJoint(clip, map, map.root_forward.second)) -
                Position(pose, MappedSourceJoint(clip, map, map.root_forward.first));
  }
  return d;
}

// Hip to toe: the bones between them when the toe descends from the hip (rigid, whatever the
// pose), else (keypoint files, whose points hang off one root) the distance with the leg
// nearly extended, the 90th percentile over the clip.
double LegLength(const mocap::Clip& clip, const Poses& poses, int hip, int toe) {
  double bones = 0.0;
  for (int j = toe; j >= 0; j = clip.skeleton.joints[j].parent) {
    if (j == hip) return bones;
    int parent = clip.skeleton.joints[j].parent;
    if (parent >= 0) bones += (Position(poses[0], j) - Position(poses[0], parent)).norm();
  }
  std::vector<double> lengths;
  for (const auto& pose : poses) lengths.push_back((Position(pose, hip) - Position(pose, toe)).norm());
  return Percentile(lengths, 0.9);
}

// The map's scale chain, or (a map with a fixed scale) its first three-joint keypoint chain
// from an anchor: hip, knee, ankle in the shipped maps.
std::vector<std::string> HumanoidLegChain(const SkeletonMap& map) {
  if (map.scale_source.size() >= 2) return map.scale_source;
  auto parent_of = [&](const std::string& source) -> std::string {
    for (const auto& k : map.keypoints)
      if (k.source == source) return k.parent;
    return "";
  };
  for (const auto& k : map.keypoints) {
    const std::string knee = k.parent, hip = knee.empty() ? "" : parent_of(knee);
    if (!hip.empty() && parent_of(hip).empty()) return {hip, knee, k.source};
  }
  return {};
}

struct Unit {
  double metres;
  const char* name;
};
constexpr Unit kUnits[] = {{1.0, "metres"},
                           {0.01, "centimetres"},
                           {0.001, "millimetres"},
                           {0.0254, "inches"},
                           {0.3048, "feet"},
                           {0.056444, "CMU units (0.056444 m)"},
                           {0.00056444, "CMU units x 0.01 (0.00056444 m)"}};

}  // namespace

SourceFrame DetectSourceFrame(const mocap::Clip& clip, const SkeletonMap& map) {
  if (clip.num_frames < 1) throw core::FormatError("'" + clip.source + "' has no frames");
  Poses poses(clip.num_frames);
  for (int f = 0; f < clip.num_frames; ++f) mocap::GlobalPose(clip, f, &poses[f]);
  SourceFrame frame;

  // Units: the leg in file units against a typical leg. Humanoids: the scale chain (hip, knee,
  // ankle), whose bones are rigid; quadrupeds: hip to toe, nearly extended (90th percentile).
  std::vector<double> lengths;
  double reference_m = kHumanLegM;
  std::vector<std::string> leg_chain = map.method == "humanoid" ? HumanoidLegChain(map) : std::vector<std::string>();
  if (leg_chain.size() >= 2) {
    std::vector<int> chain;
    for (const auto& n : leg_chain) chain.push_back(MappedSourceJoint(clip, map, n));
    for (const auto& pose : poses) {
      double length = 0.0;
      for (size_t i = 1; i < chain.size(); ++i) length += (Position(pose, chain[i]) - Position(pose, chain[i - 1])).norm();
      lengths.push_back(length);
    }
    frame.leg_length = Percentile(lengths, 0.5);
  } else {
    reference_m = map.method == "quadruped" ? kDogLegM : kHumanLegM;
    double sum = 0.0;
    int legs = 0;
    for (const auto& leg : map.legs) {
      int hip = MappedSourceJoint(clip, map, leg.source_hip), toe = MappedSourceJoint(clip, map, leg.source_toe);
      sum += LegLength(clip, poses, hip, toe);
      ++legs;
    }
    frame.leg_length = legs > 0 ? sum / legs : 0.0;
  }
  if (!(frame.leg_length > 0) || !std::isfinite(frame.leg_length)) {
    throw core::FormatError("'" + clip.source + "': the legs the map names have zero length",
                            "check the map's scale chain and legs against csi-inspect " + clip.source);
  }
  const double estimate = reference_m / frame.leg_length;
  frame.units_m = estimate;
  frame.units_name = "estimated";
  double best = std::log(1.5);
  for (const Unit& u : kUnits) {
    double distance = std::abs(std::log(estimate / u.metres));
    if (distance < best) best = distance, frame.units_m = u.metres, frame.units_name = u.name;
  }

  // Up: gravity over the whole clip (the mean of the per-frame up directions).
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& pose : poses) {
    Eigen::Vector3d u = PoseDirections(pose, clip, map).up;
    if (u.norm() > 0) up += u.normalized();
  }
  if (!(up.norm() > 1e-9)) throw core::FormatError("'" + clip.source + "': the map's joints give no up direction");
  frame.up_axis = NearestAxis(up, -1);
  const int up_index = frame.up_axis[1] - 'x';

  // Forward: the rest pose when it stands upright like the clip, else the first frame.
  std::vector<Eigen::Isometry3d> rest;
  mocap::RestPose(clip.skeleton, &rest);
  Directions at_rest = PoseDirections(rest, clip, map);
  // Keypoint files have no rest pose of their own: theirs is frame 0.
  double rest_offset = 0.0;
  for (size_t j = 0; j < rest.size(); ++j) {
    rest_offset = std::max(rest_offset, (rest[j].translation() - poses[0][j].translation()).norm());
  }
  bool rest_upright = rest_offset > 1e-6 * frame.leg_length && at_rest.up.norm() > 1e-9 &&
                      NearestAxis(at_rest.up, -1) == frame.up_axis && at_rest.forward.norm() > 1e-9;
  Eigen::Vector3d forward = rest_upright ? at_rest.forward : PoseDirections(poses[0], clip, map).forward;
  frame.forward_from = rest_upright ? "the rest pose" : "frame 0";
  forward[up_index] = 0.0;
  if (!(forward.norm() > 1e-9)) throw core::FormatError("'" + clip.source + "': the map's joints give no forward direction");
  frame.forward_axis = NearestAxis(forward, up_index);
  return frame;
}

mocap::ImportOptions ResolveImport(const SkeletonMap& map, const SourceFrame& detected, const std::string& source,
                                   std::vector<std::string>* warnings) {
  mocap::ImportOptions import = map.import;
  auto warn = [&](const std::string& message) {
    core::LogWarning(message);
    if (warnings) warnings->push_back(message);
  };
  if (import.units_m > 0) {
    double ratio = import.units_m / detected.units_m;
    if (ratio > 1.5 || ratio < 1 / 1.5) {
      warn("map '" + map.name + "' says units_m " + std::to_string(import.units_m) + " but '" + source +
           "' looks like " + detected.units_name + " (" + std::to_string(detected.units_m) + " m: its leg is " +
           std::to_string(detected.leg_length) + " units); using the map's");
    }
  } else {
    import.units_m = detected.units_m;
  }
  if (!import.up_axis.empty() && import.up_axis != detected.up_axis) {
    warn("map '" + map.name + "' says up_axis " + import.up_axis + " but '" + source + "' stands along " +
         detected.up_axis + "; using the map's");
  }
  if (import.up_axis.empty()) import.up_axis = detected.up_axis;
  // A facing read at frame 0 says where the subject starts, not how the file is oriented.
  if (!import.forward_axis.empty() && import.forward_axis != detected.forward_axis &&
      detected.forward_from == "the rest pose") {
    warn("map '" + map.name + "' says forward_axis " + import.forward_axis + " but '" + source + "' faces " +
         detected.forward_axis + " in " + detected.forward_from + "; using the map's");
  }
  if (import.forward_axis.empty()) import.forward_axis = detected.forward_axis;
  if (import.forward_axis[1] == import.up_axis[1]) {  // a map's up with the data's forward
    throw core::FormatError("map '" + map.name + "': up_axis " + import.up_axis + " and forward_axis " +
                                import.forward_axis + " are one axis for '" + source + "'",
                            "give both source axes in the map, or neither");
  }
  return import;
}

}  // namespace csi::motion
