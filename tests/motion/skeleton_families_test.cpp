// --map auto, units and axes from the data, and the quality gates, on files the test writes:
// the shipped demo walk (CMU cgspeed naming, CMU units, Y up, facing +Z) rewritten as each
// supported skeleton family would spell it (names, prefixes, end sites), in other units and
// with other axes, written as BVH, ASCII FBX or ASF/AMC, and a procedural dog in the Zhang et al. 2018 naming.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/clip.h"
#include "mocap/joint_names.h"
#include "mocap/mocap_io.h"
#include "motion/map_choice.h"
#include "motion/map_inference.h"
#include "motion/retarget_clip.h"
#include "shipped_robot.h"
#include "test_util.h"

namespace csi::motion {
namespace {

using Rename = std::map<std::string, std::string>;

// A signed axis permutation (a proper rotation) taking the demo's file axes to another file's.
Eigen::Matrix3d Turn(const std::string& up, const std::string& forward) {
  // The demo is Y up, facing +Z: FileToWorld gives world_from_demo; world_from_other likewise.
  return mocap::FileToWorld(up, forward).transpose() * mocap::FileToWorld("+y", "+z");
}

// Writes `clip` (file coordinates, as ReadMocapFile gives it) as BVH: joint names through
// `rename` (then `prefix`), lengths times `scale`, every coordinate turned by `turn`. A leaf
// named EndSite_* by the reader goes back as an End Site unless it is renamed, then it becomes
// a joint of its own (how FBX-born skeletons carry `LeftToe_End`).
void WriteBvh(const std::string& path, const mocap::Clip& clip, const Rename& rename, const std::string& prefix,
              double scale, const Eigen::Matrix3d& turn) {
  const int n = clip.skeleton.size();
  std::vector<std::vector<int>> children(n);
  for (int j = 1; j < n; ++j) children[clip.skeleton.joints[j].parent].push_back(j);
  auto name = [&](int j) {
    const std::string& original = clip.skeleton.joints[j].name;
    auto it = rename.find(original);
    return prefix + (it == rename.end() ? original : it->second);
  };
  auto end_site = [&](int j) {
    return clip.skeleton.joints[j].name.rfind("EndSite_", 0) == 0 && !rename.count(clip.skeleton.joints[j].name);
  };
  std::ostringstream out;
  out.precision(9);
  std::vector<int> channels;  // joints with rotation channels, in file order
  std::function<void(int, int)> write = [&](int j, int depth) {
    std::string pad(2 * depth, ' ');
    Eigen::Vector3d offset = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(scale * (turn * clip.translation(0, j)));
    if (end_site(j)) {
      out << pad << "End Site\n" << pad << "{\n" << pad << "  OFFSET " << offset.transpose() << "\n" << pad << "}\n";
      return;
    }
    out << pad << (j == 0 ? "ROOT " : "JOINT ") << name(j) << "\n" << pad << "{\n";
    out << pad << "  OFFSET " << offset.transpose() << "\n";
    out << pad << "  CHANNELS " << (j == 0 ? "6 Xposition Yposition Zposition " : "3 ") << "Zrotation Yrotation Xrotation\n";
    channels.push_back(j);
    for (int c : children[j]) write(c, depth + 1);
    if (children[j].empty()) out << pad << "  End Site\n" << pad << "  {\n" << pad << "    OFFSET 0 0 0\n" << pad << "  }\n";
    out << pad << "}\n";
  };
  out << "HIERARCHY\n";
  write(0, 0);
  out << "MOTION\nFrames: " << clip.num_frames << "\nFrame Time: " << 1.0 / clip.fps << "\n";
  const Eigen::Quaterniond turn_q(turn);
  for (int f = 0; f < clip.num_frames; ++f) {
    for (int j : channels) {
      if (j == 0) out << (scale * (turn * clip.translation(f, 0))).transpose() << " ";
      Eigen::Matrix3d r = (turn_q * clip.rotation(f, j) * turn_q.conjugate()).toRotationMatrix();
      Eigen::Vector3d zyx = r.eulerAngles(2, 1, 0) * 180.0 / M_PI;
      out << zyx.transpose() << " ";
    }
    out << "\n";
  }
  core::WriteFileAtomically(path, out.str());
}

// Writes `clip` as an ASCII FBX 7.4 file, the way MotionBuilder or Mixamo export a skeleton:
// a LimbNode Model per joint (its rest offset as Lcl Translation), one AnimationCurveNode per
// animated property (Lcl Rotation of every joint, Lcl Translation of the root) with a curve per
// axis keyed at every frame (FBX time, 46186158000 ticks a second), the rate as GlobalSettings'
// TimeMode (or CustomFrameRate), and the parent links as Connections. Names, `scale` and `turn`
// as WriteBvh; a leaf named EndSite_* by the reader becomes `PARENT_end`, FBX's end-site style,
// unless it is renamed. Rotations are Euler XYZ in degrees (FBX's default RotationOrder:
// R = Rz Ry Rx). Debian's assimp cannot write a skeleton FBX that it reads back (binary: its
// importer rejects the block offsets; ASCII: a 6-joint chain at 24 fps), hence this writer.
void WriteFbx(const std::string& path, const mocap::Clip& clip, const Rename& rename, const std::string& prefix,
              double scale, const Eigen::Matrix3d& turn) {
  constexpr int64_t kTicksPerSecond = 46186158000;
  const int n = clip.skeleton.size();
  std::vector<std::string> names(n);
  for (int j = 0; j < n; ++j) {
    const std::string& original = clip.skeleton.joints[j].name;
    auto it = rename.find(original);
    if (it != rename.end()) names[j] = prefix + it->second;
    else if (original.rfind("EndSite_", 0) == 0) names[j] = names[clip.skeleton.joints[j].parent] + "_end";
    else names[j] = prefix + original;
  }
  // FBX's frame-rate modes (FbxTime::EMode) for the rates it names; any other is custom (14).
  const std::map<int, int> modes = {{120, 1}, {100, 2}, {60, 3}, {50, 4}, {48, 5}, {30, 6}, {25, 10}, {24, 11}};
  const auto mode = modes.find(static_cast<int>(std::lround(clip.fps)));
  const bool named_rate = mode != modes.end() && std::abs(clip.fps - mode->first) < 1e-9;
  std::ostringstream out;
  out.precision(9);
  out << "; FBX 7.4.0 project file\n"
      << "FBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n\tCreator: \"csi tests\"\n}\n"
      << "GlobalSettings:  {\n\tVersion: 1000\n\tProperties70:  {\n"
      << "\t\tP: \"UnitScaleFactor\", \"double\", \"Number\", \"\",1\n"
      << "\t\tP: \"TimeMode\", \"enum\", \"\", \"\"," << (named_rate ? mode->second : 14) << "\n"
      << "\t\tP: \"CustomFrameRate\", \"double\", \"Number\", \"\"," << (named_rate ? -1.0 : clip.fps) << "\n"
      << "\t}\n}\nObjects:  {\n";
  int64_t next_id = 1000;
  std::vector<std::string> connections;
  auto connect = [&](int64_t child, int64_t parent, const std::string& property = "") {
    connections.push_back("\tC: \"" + std::string(property.empty() ? "OO" : "OP") + "\"," + std::to_string(child) + "," +
                          std::to_string(parent) + (property.empty() ? "" : ", \"" + property + "\""));
  };
  std::vector<int64_t> model(n);
  for (int j = 0; j < n; ++j) {
    model[j] = next_id++;
    const Eigen::Vector3d offset = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(scale * (turn * clip.translation(0, j)));
    out << "\tModel: " << model[j] << ", \"Model::" << names[j] << "\", \"LimbNode\" {\n\t\tVersion: 232\n"
        << "\t\tProperties70:  {\n\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\"," << offset.x() << ","
        << offset.y() << "," << offset.z() << "\n\t\t}\n\t}\n";
    const int64_t attribute = next_id++;
    out << "\tNodeAttribute: " << attribute << ", \"NodeAttribute::" << names[j] << "\", \"LimbNode\" {\n"
        << "\t\tTypeFlags: \"Skeleton\"\n\t}\n";
    connect(attribute, model[j]);
    connect(model[j], j == 0 ? 0 : model[clip.skeleton.joints[j].parent]);
  }
  const int64_t stack = next_id++, layer = next_id++;
  out << "\tAnimationStack: " << stack << ", \"AnimStack::Take 001\", \"\" {\n\t}\n"
      << "\tAnimationLayer: " << layer << ", \"AnimLayer::BaseLayer\", \"\" {\n\t}\n";
  connect(layer, stack);
  std::ostringstream times;
  for (int f = 0; f < clip.num_frames; ++f) {
    times << (f ? "," : "") << static_cast<int64_t>(std::llround(f * static_cast<double>(kTicksPerSecond) / clip.fps));
  }
  // One curve node of `property` on joint j, its three curves from value(f) (a 3-vector).
  auto animate = [&](int j, const char* property, const char* short_name, const std::function<Eigen::Vector3d(int)>& value) {
    const int64_t node = next_id++;
    out << "\tAnimationCurveNode: " << node << ", \"AnimCurveNode::" << short_name << "\", \"\" {\n\t\tProperties70:  {\n";
    for (const char* axis : {"X", "Y", "Z"}) out << "\t\t\tP: \"d|" << axis << "\", \"Number\", \"\", \"A\",0\n";
    out << "\t\t}\n\t}\n";
    connect(node, layer);
    connect(node, model[j], property);
    for (int k = 0; k < 3; ++k) {
      const int64_t curve = next_id++;
      out << "\tAnimationCurve: " << curve << ", \"AnimCurve::\", \"\" {\n\t\tDefault: 0\n\t\tKeyVer: 4008\n"
          << "\t\tKeyTime: *" << clip.num_frames << " {\n\t\t\ta: " << times.str() << "\n\t\t}\n"
          << "\t\tKeyValueFloat: *" << clip.num_frames << " {\n\t\t\ta: ";
      for (int f = 0; f < clip.num_frames; ++f) out << (f ? "," : "") << value(f)[k];
      out << "\n\t\t}\n\t}\n";
      connect(curve, node, std::string("d|") + "XYZ"[k]);
    }
  };
  const Eigen::Quaterniond turn_q(turn);
  for (int j = 0; j < n; ++j) {
    if (clip.skeleton.joints[j].name.rfind("EndSite_", 0) == 0) continue;
    animate(j, "Lcl Rotation", "R", [&](int f) {
      const Eigen::Matrix3d r = (turn_q * clip.rotation(f, j) * turn_q.conjugate()).toRotationMatrix();
      const Eigen::Vector3d zyx = r.eulerAngles(2, 1, 0) * 180.0 / M_PI;
      return Eigen::Vector3d(zyx[2], zyx[1], zyx[0]);
    });
    if (j == 0) animate(0, "Lcl Translation", "T", [&](int f) { return Eigen::Vector3d(scale * (turn * clip.translation(f, 0))); });
  }
  out << "}\nConnections:  {\n";
  for (const std::string& c : connections) out << c << "\n";
  out << "}\n";
  core::WriteFileAtomically(path, out.str());
}

mocap::Clip DemoWalk() {
  return mocap::ReadMocapFile(csi::testing::SourcePath("data/mocap/demo/walk.bvh"), mocap::ImportOptions());
}

Rename Sides(const Rename& left) {  // the Left* renames and their Right* twins
  Rename both = left;
  auto swap_side = [](std::string s) {
    for (auto [l, r] : {std::pair<std::string, std::string>{"Left", "Right"}, {"_L_", "_R_"}, {"LHip", "RHip"}}) {
      size_t at = s.find(l);
      if (at != std::string::npos) s.replace(at, l.size(), r);
    }
    return s;
  };
  for (const auto& [from, to] : left) both[swap_side(from)] = swap_side(to);
  return both;
}

const Rename kMotionBuilder = Sides({{"LeftHip", "LeftUpLeg"}, {"LeftKnee", "LeftLeg"}, {"LeftAnkle", "LeftFoot"},
                                     {"LeftToe", "LeftToeBase"}, {"lowerback", "LowerBack"}, {"Chest", "Spine"},
                                     {"Chest2", "Spine1"}, {"lowerneck", "Neck"}, {"Neck", "Neck1"},
                                     {"LeftCollar", "LeftShoulder"}, {"LeftShoulder", "LeftArm"},
                                     {"LeftElbow", "LeftForeArm"}, {"LeftWrist", "LeftHand"}});
const Rename kLafan1 = Sides({{"LeftHip", "LeftUpLeg"}, {"LeftKnee", "LeftLeg"}, {"LeftAnkle", "LeftFoot"},
                              {"lowerback", "Spine"}, {"Chest", "Spine1"}, {"Chest2", "Spine2"},
                              {"lowerneck", "Neck"}, {"Neck", "Neck1"}, {"LeftCollar", "LeftShoulder"},
                              {"LeftShoulder", "LeftArm"}, {"LeftElbow", "LeftForeArm"}, {"LeftWrist", "LeftHand"}});
const Rename kMixamo = Sides({{"LeftHip", "LeftUpLeg"}, {"LeftKnee", "LeftLeg"}, {"LeftAnkle", "LeftFoot"},
                              {"LeftToe", "LeftToeBase"}, {"EndSite_LeftToe", "LeftToe_End"},
                              {"lowerback", "Spine"}, {"Chest", "Spine1"}, {"Chest2", "Spine2"},
                              {"lowerneck", "Neck"}, {"Neck", "Neck1"}, {"LeftCollar", "LeftShoulder"},
                              {"LeftShoulder", "LeftArm"}, {"LeftElbow", "LeftForeArm"}, {"LeftWrist", "LeftHand"}});
const Rename kCharacterCreator =
    Sides({{"Hips", "CC_Base_Hip"}, {"lowerback", "CC_Base_Pelvis"}, {"LeftHip", "CC_Base_L_Thigh"},
           {"LeftKnee", "CC_Base_L_Calf"}, {"LeftAnkle", "CC_Base_L_Foot"}, {"LeftToe", "CC_Base_L_ToeBase"},
           {"EndSite_LeftToe", "CC_Base_L_MidToe1"}, {"Chest", "CC_Base_Spine01"}, {"Chest2", "CC_Base_Spine02"},
           {"Head", "CC_Base_Head"}, {"LeftCollar", "CC_Base_L_Clavicle"}, {"LeftShoulder", "CC_Base_L_Upperarm"},
           {"LeftElbow", "CC_Base_L_Forearm"}, {"LeftWrist", "CC_Base_L_Hand"}});

// cgspeed's Daz-friendly release: lower-case l/r names, a buttock connector above each thigh, and
// no toe joint (the foot's End Site is the toe tip; WithoutJoint below takes the demo's toes out).
const Rename kDaz = {{"Hips", "hip"},         {"lowerback", "abdomen"},   {"Chest2", "chest"},      {"Neck", "neck"},
                     {"Head", "head"},        {"LHipJoint", "lButtock"},  {"LeftHip", "lThigh"},    {"LeftKnee", "lShin"},
                     {"LeftAnkle", "lFoot"},  {"RHipJoint", "rButtock"},  {"RightHip", "rThigh"},   {"RightKnee", "rShin"},
                     {"RightAnkle", "rFoot"}, {"LeftCollar", "lCollar"},  {"LeftShoulder", "lShldr"}, {"LeftElbow", "lForeArm"},
                     {"LeftWrist", "lHand"},  {"RightCollar", "rCollar"}, {"RightShoulder", "rShldr"}, {"RightElbow", "rForeArm"},
                     {"RightWrist", "rHand"}};

// The clip without joint `name`: its children hang off its parent, carried through its transform
// at each frame (a leaf's offset, which BVH keeps constant, through its first frame's).
mocap::Clip WithoutJoint(const mocap::Clip& clip, const std::string& name) {
  const int drop = clip.skeleton.Find(name);
  EXPECT_GT(drop, 0) << name;
  const int n = clip.skeleton.size();
  std::vector<int> kept, index(n, -1);
  for (int j = 0; j < n; ++j)
    if (j != drop) index[j] = static_cast<int>(kept.size()), kept.push_back(j);
  mocap::Clip out = clip;
  out.skeleton.joints.clear();
  for (int j : kept) {
    mocap::MocapJoint joint = clip.skeleton.joints[j];
    if (joint.parent == drop) {
      joint.rest_translation = clip.skeleton.joints[drop].rest_translation +
                               clip.skeleton.joints[drop].rest_rotation * joint.rest_translation;
      joint.rest_rotation = clip.skeleton.joints[drop].rest_rotation * joint.rest_rotation;
      joint.parent = clip.skeleton.joints[drop].parent;
    }
    if (joint.parent >= 0) joint.parent = index[joint.parent];
    out.skeleton.joints.push_back(joint);
  }
  out.translations.clear();
  out.rotations.clear();
  for (int f = 0; f < clip.num_frames; ++f) {
    for (int j : kept) {
      Eigen::Vector3d t = clip.translation(f, j);
      Eigen::Quaterniond r = clip.rotation(f, j);
      if (clip.skeleton.joints[j].parent == drop) {
        t = clip.translation(f, drop) + clip.rotation(f, drop) * t;
        r = clip.rotation(f, drop) * r;
      }
      out.translations.push_back(t);
      out.rotations.push_back(r);
    }
  }
  return out;
}

// The same clip as CMU ASF/AMC (`NN.asf` + `NN_01.amc`, `length 0.45`: a unit is 0.0254 / 0.45 m,
// the CMU unit, so the clip's values go in as they are; degrees). An ASF joint sits at its parent bone's tip, so each BVH joint becomes one
// bone per distinct child offset (the first keeps the joint's name, the others `NAME_2`, ...,
// all rotating alike); rotations use axis 0 0 0 XYZ (the bone frame is the world's at rest).
// `rename` gives the ASF bone names; the BVH root becomes the ASF root.
void WriteAsfAmc(const std::string& asf_path, const std::string& amc_path, const mocap::Clip& clip, const Rename& rename,
                 const Eigen::Matrix3d& turn) {
  const int n = clip.skeleton.size();
  std::vector<std::vector<int>> children(n);
  for (int j = 1; j < n; ++j) children[clip.skeleton.joints[j].parent].push_back(j);
  auto offset = [&](int j) { return Eigen::Vector3d(turn * clip.translation(0, j)); };
  struct AsfBone {
    std::string name, parent;
    Eigen::Vector3d tip;
    int joint;
  };
  std::vector<AsfBone> bones;
  std::map<int, std::string> attach;  // BVH joint -> the ASF bone (or root) whose tip it sits at
  // The root's children sit at the root in ASF; one away from it hangs off a still connector bone.
  for (int c : children[0]) {
    attach[c] = "root";
    if (offset(c).norm() < 1e-9) continue;
    const std::string connector = "root_to_" + rename.at(clip.skeleton.joints[c].name);
    bones.push_back({connector, "root", offset(c), -1});
    attach[c] = connector;
  }
  for (int j = 1; j < n; ++j) {
    if (clip.skeleton.joints[j].name.rfind("EndSite_", 0) == 0) continue;
    std::vector<Eigen::Vector3d> tips;
    for (int c : children[j]) {
      size_t g = 0;
      while (g < tips.size() && (tips[g] - offset(c)).norm() > 1e-9) ++g;
      if (g == tips.size()) tips.push_back(offset(c));
      attach[c] = rename.at(clip.skeleton.joints[j].name) + (g ? "_" + std::to_string(g + 1) : "");
    }
    if (tips.empty()) tips.push_back(Eigen::Vector3d::Zero());
    for (size_t g = 0; g < tips.size(); ++g) {
      bones.push_back({rename.at(clip.skeleton.joints[j].name) + (g ? "_" + std::to_string(g + 1) : ""), attach.at(j),
                       tips[g], j});
    }
  }
  std::ostringstream asf;
  asf.precision(9);
  asf << ":version 1.10\n:name csi_test\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n:documentation\n"
      << "  written by the csi tests\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n"
      << "  orientation 0 0 0\n:bonedata\n";
  for (size_t b = 0; b < bones.size(); ++b) {
    double length = bones[b].tip.norm();
    Eigen::Vector3d direction = length > 0 ? Eigen::Vector3d(bones[b].tip / length) : Eigen::Vector3d::UnitZ();
    asf << "  begin\n    id " << b + 1 << "\n    name " << bones[b].name << "\n    direction " << direction.transpose()
        << "\n    length " << length << "\n    axis 0 0 0 XYZ\n    dof rx ry rz\n  end\n";
  }
  asf << ":hierarchy\n  begin\n";
  std::vector<std::string> parents = {"root"};
  for (const auto& b : bones) parents.push_back(b.name);
  for (const auto& parent : parents) {
    std::string line;
    for (const auto& b : bones)
      if (b.parent == parent) line += " " + b.name;
    if (!line.empty()) asf << "    " << parent << line << "\n";
  }
  asf << "  end\n";
  core::WriteFileAtomically(asf_path, asf.str());
  std::ostringstream amc;
  amc.precision(9);
  amc << ":FULLY-SPECIFIED\n:DEGREES\n";
  const Eigen::Quaterniond turn_q(turn);
  // Returns a vector, not the expression: that would refer to `zyx` after it is gone.
  auto euler_xyz = [&](int f, int j) -> Eigen::Vector3d {  // Rz * Ry * Rx, written rx ry rz
    Eigen::Vector3d zyx = (turn_q * clip.rotation(f, j) * turn_q.conjugate()).toRotationMatrix().eulerAngles(2, 1, 0);
    return Eigen::Vector3d(zyx[2], zyx[1], zyx[0]) * 180.0 / M_PI;
  };
  for (int f = 0; f < clip.num_frames; ++f) {
    amc << f + 1 << "\nroot " << (turn * clip.translation(f, 0)).transpose() << " " << euler_xyz(f, 0).transpose() << "\n";
    for (const auto& b : bones) {
      amc << b.name << " " << (b.joint < 0 ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(euler_xyz(f, b.joint))).transpose() << "\n";
    }
  }
  core::WriteFileAtomically(amc_path, amc.str());
}

const Rename kAsf = {{"LHipJoint", "lhipjoint"}, {"LeftHip", "lfemur"}, {"LeftKnee", "ltibia"}, {"LeftAnkle", "lfoot"},
                     {"LeftToe", "ltoes"}, {"RHipJoint", "rhipjoint"}, {"RightHip", "rfemur"}, {"RightKnee", "rtibia"},
                     {"RightAnkle", "rfoot"}, {"RightToe", "rtoes"}, {"lowerback", "lowerback"}, {"Chest", "upperback"},
                     {"Chest2", "thorax"}, {"lowerneck", "lowerneck"}, {"Neck", "upperneck"}, {"Head", "head"},
                     {"LeftCollar", "lclavicle"}, {"LeftShoulder", "lhumerus"}, {"LeftElbow", "lradius"},
                     {"LeftWrist", "lwrist"}, {"RightCollar", "rclavicle"}, {"RightShoulder", "rhumerus"},
                     {"RightElbow", "rradius"}, {"RightWrist", "rwrist"}};

struct Family {
  const char* name;          // the family --map auto must find
  const Rename* rename;
  const char* prefix;
  double metres_per_unit;    // the file's units
  const char* up;
  const char* forward;
};

// Retargets the written file with --map auto onto `robot` and checks everything the data
// decide: family, units, axes, gates, and that the walk still goes forward at ~1 m/s.
void CheckFamily(const Family& family, const std::string& robot_name, const std::string& format = "bvh") {
  SCOPED_TRACE(std::string(family.name) + " " + family.prefix + " " + family.up + family.forward + " on " + robot_name +
               " as " + format);
  csi::testing::TempDir dir;
  const std::string path = dir / ("clip." + format);
  const Rename none;
  mocap::Clip walk = DemoWalk();
  if (family.rename == &kDaz) walk = WithoutJoint(WithoutJoint(walk, "LeftToe"), "RightToe");
  (format == "fbx" ? WriteFbx : WriteBvh)(path, walk, family.rename ? *family.rename : none, family.prefix,
                                          0.056444 / family.metres_per_unit, Turn(family.up, family.forward));
  SourceClip source = LoadSourceClip(path, "auto", robot_name);
  EXPECT_EQ(source.map.family, family.name);
  EXPECT_NEAR(source.import.units_m / family.metres_per_unit, 1.0, 1e-9) << source.detected.units_name;
  EXPECT_EQ(source.import.up_axis, family.up);
  EXPECT_EQ(source.import.forward_axis, family.forward);
  robot::Robot robot = csi::testing::LoadShippedRobot(robot_name);
  RetargetedClip solved = RetargetClip(robot, source.map, source.clip, 50, SpacetimeOptions::WithIterations(6));
  for (const auto& g : solved.gates) EXPECT_TRUE(!g.checked || g.passed) << g.name << ": " << g.detail;
  EXPECT_TRUE(solved.gates[3].checked) << "every shipped humanoid map names its feet";
  EXPECT_LT(solved.quality.keypoint_error_mean_m, robot_name == "h1" ? 0.04 : 0.03);
  const auto& roots = solved.motion.world_from_root;
  double forward = roots.back().translation().x() - roots.front().translation().x();
  EXPECT_NEAR(forward / 4.0, robot_name == "h1" ? 1.0 : 0.5, robot_name == "h1" ? 0.15 : 0.1) << "walks along +X";
}

TEST(SkeletonFamilies, EachHumanFamilyIsFoundWithItsUnitsAndAxes) {
  const Family families[] = {
      {"cmu_cgspeed_bvh", nullptr, "", 0.056444, "+y", "+z"},
      {"cmu_motionbuilder", &kMotionBuilder, "", 0.056444, "+y", "+z"},     // the cgspeed MotionBuilder BVH
      {"cmu_motionbuilder", &kMotionBuilder, "Character1_", 0.01, "+z", "+x"},  // a HumanIK character, cm, Z up
      {"lafan1", &kLafan1, "", 0.01, "+y", "+z"},
      {"mixamo", &kMixamo, "mixamorig:", 0.01, "+y", "+z"},
      {"mixamo", &kMixamo, "mixamorig:", 1.0, "+z", "-y"},
      {"character_creator", &kCharacterCreator, "", 0.01, "+y", "+z"},
      {"cmu_cgspeed_bvh", nullptr, "", 0.0254, "-x", "+y"},  // inches, an odd exporter
      {"cmu_daz", &kDaz, "", 0.056444, "+y", "+z"},          // cgspeed's Daz-friendly release
  };
  for (const auto& family : families) CheckFamily(family, "h1");
  CheckFamily(families[1], "bruce");
  CheckFamily(families[3], "bruce");
  CheckFamily(families[8], "bruce");
}

// The FBX files users have: CMU in the MotionBuilder naming with `_end` leaves in the units of
// the IsaacGymEnvs export (CMU units x 0.01), a HumanIK character in cm, Z up, and Mixamo.
TEST(SkeletonFamilies, EachFamilyIsFoundInAnFbxFile) {
  const Family families[] = {
      {"cmu_motionbuilder", &kMotionBuilder, "", 0.00056444, "+y", "+z"},
      {"cmu_motionbuilder", &kMotionBuilder, "Character1_", 0.01, "+z", "+x"},
      {"mixamo", &kMixamo, "mixamorig:", 0.01, "+y", "+z"},
  };
  for (const auto& family : families) CheckFamily(family, "h1", "fbx");
  CheckFamily(families[2], "bruce", "fbx");
}

// The writer itself: joints, rate and frame count come back through assimp as written, at a rate
// FBX names (60) and at a custom one (37.5).
TEST(SkeletonFamilies, TheFbxWriterReadsBackThroughAssimp) {
  for (double fps : {60.0, 37.5}) {
    SCOPED_TRACE(fps);
    csi::testing::TempDir dir;
    mocap::Clip walk = DemoWalk();
    walk.fps = fps;
    WriteFbx(dir / "walk.fbx", walk, kMotionBuilder, "", 1.0, Eigen::Matrix3d::Identity());
    const mocap::Clip back = mocap::ReadMocapFile(dir / "walk.fbx", mocap::ImportOptions());
    EXPECT_EQ(back.skeleton.size(), walk.skeleton.size());
    EXPECT_NEAR(back.fps, fps, 1e-6);
    EXPECT_EQ(back.num_frames, walk.num_frames);
    EXPECT_GE(mocap::FindJoint(back.skeleton, "LeftToeBase_end"), 0);
    // Forward kinematics agree: the left toe's path in the file's frame.
    const int toe_bvh = mocap::FindJoint(walk.skeleton, "EndSite_LeftToe"), toe_fbx = mocap::FindJoint(back.skeleton, "LeftToeBase_end");
    std::vector<Eigen::Isometry3d> written, read;
    for (int f : {0, walk.num_frames / 2, walk.num_frames - 1}) {
      mocap::GlobalPose(walk, f, &written);
      mocap::GlobalPose(back, f, &read);
      EXPECT_LT((read[toe_fbx].translation() - written[toe_bvh].translation()).norm(), 1e-4) << "frame " << f;
    }
  }
}

TEST(SkeletonFamilies, CmuAsfAmcIsFoundAndWalks) {
  for (const char* up : {"+y", "+z"}) {
    SCOPED_TRACE(up);
    csi::testing::TempDir dir;
    const std::string forward = std::string(up) == "+y" ? "+z" : "+x";
    const mocap::Clip walk = DemoWalk();
    WriteAsfAmc(dir / "01.asf", dir / "01_01.amc", walk, kAsf, Turn(up, forward));
    // An AMC carries no rate (the map's 120 fps is CMU's): the demo's 60 is given, as --amc_fps would.
    SourceClip source = LoadSourceClip(dir / "01_01.amc", "auto", "h1", "", walk.fps);
    EXPECT_EQ(source.map.family, "cmu_asf");
    EXPECT_EQ(source.import.units_m, 1.0) << "the ASF reader converts Acclaim lengths to metres";
    EXPECT_EQ(source.import.up_axis, up);
    EXPECT_EQ(source.import.forward_axis, forward);
    robot::Robot h1 = robot::LoadRobot(csi::testing::SourcePath("data/robots/h1/h1.yaml"), {}, false);
    RetargetedClip solved = RetargetClip(h1, source.map, source.clip, 50, SpacetimeOptions::WithIterations(6));
    for (const auto& g : solved.gates) EXPECT_TRUE(!g.checked || g.passed) << g.name << ": " << g.detail;
    EXPECT_LT(solved.quality.keypoint_error_mean_m, 0.04);
    const auto& roots = solved.motion.world_from_root;
    EXPECT_NEAR((roots.back().translation().x() - roots.front().translation().x()) / 4.0, 1.0, 0.15);
  }
}

TEST(SkeletonFamilies, JointKeysIgnorePrefixesSeparatorsAndEndSiteStyles) {
  EXPECT_EQ(mocap::JointKey("mixamorig:LeftUpLeg"), mocap::JointKey("LeftUpLeg"));
  EXPECT_EQ(mocap::JointKey("Character1_LeftUpLeg"), mocap::JointKey("left_up_leg"));
  EXPECT_EQ(mocap::JointKey("EndSite_LeftToeBase"), mocap::JointKey("LeftToeBase_end"));
  EXPECT_EQ(mocap::JointKey("LeftToe_End"), mocap::JointKey("EndSite_LeftToe"));
  EXPECT_NE(mocap::JointKey("LeftToe"), mocap::JointKey("LeftToe_End"));
  EXPECT_EQ(mocap::JointKey("EndSite_mixamorig:Head"), mocap::JointKey("mixamorig:Head_End"));
  EXPECT_NE(mocap::JointKey("EndSite_mixamorig:Head"), mocap::JointKey("mixamorig:Head"));
  EXPECT_NE(mocap::JointKey("LeftUpLeg"), mocap::JointKey("RightUpLeg"));
  mocap::Skeleton skeleton;
  skeleton.joints = {{"Hips"}, {"left_leg"}, {"Left-Leg"}, {"Spine"}};
  EXPECT_EQ(mocap::FindJoint(skeleton, "Hips"), 0);
  EXPECT_EQ(mocap::FindJoint(skeleton, "mixamorig:Spine"), 3);
  EXPECT_EQ(mocap::FindJoint(skeleton, "LeftLeg"), -1) << "two joints share the key: no guess";
  EXPECT_EQ(mocap::FindJoint(skeleton, "Left-Leg"), 2) << "an exact spelling wins";
}

TEST(SkeletonFamilies, AnUnknownSkeletonNamesTheFamiliesAndTheJointsTheyLack) {
  csi::testing::TempDir dir;
  Rename strange = Sides({{"LeftHip", "LeftThighBone"}, {"LeftKnee", "LeftShinBone"}});
  WriteBvh(dir / "odd.bvh", DemoWalk(), strange, "", 1.0, Eigen::Matrix3d::Identity());
  try {
    ChooseMap(mocap::ReadMocapFile(dir / "odd.bvh", mocap::ImportOptions()).skeleton, "h1", dir / "odd.bvh");
    ADD_FAILURE() << "no shipped map should fit";
  } catch (const core::FormatError& e) {
    std::string message = e.what();
    for (const char* family : {"cmu_cgspeed_bvh", "cmu_motionbuilder", "lafan1", "mixamo", "character_creator", "cmu_asf"}) {
      EXPECT_NE(message.find(family), std::string::npos) << family << " missing from: " << message;
    }
    EXPECT_NE(message.find("lacks LeftHip"), std::string::npos) << message;
  }
  // A robot no shipped map is written for.
  EXPECT_THROW(ChooseMap(DemoWalk().skeleton, "hexapod", "walk.bvh"), core::FormatError);
}

TEST(SkeletonFamilies, AMapsValuesWinButDisagreementsAreWarned) {
  SkeletonMap map = LoadSkeletonMap(csi::testing::SourcePath("data/maps/cmu_cgspeed_bvh_h1.yaml"));
  mocap::Clip clip = DemoWalk();
  SourceFrame detected = DetectSourceFrame(clip, map);
  EXPECT_EQ(detected.up_axis, "+y");
  EXPECT_EQ(detected.forward_axis, "+z");
  EXPECT_EQ(detected.forward_from, "the rest pose");
  EXPECT_DOUBLE_EQ(detected.units_m, 0.056444);
  std::vector<std::string> warnings;
  ResolveImport(map, detected, "walk.bvh", &warnings);
  EXPECT_TRUE(warnings.empty());
  map.import.units_m = 0.01;
  map.import.up_axis = "+z";
  map.import.forward_axis = "+x";
  mocap::ImportOptions import = ResolveImport(map, detected, "walk.bvh", &warnings);
  EXPECT_EQ(import.units_m, 0.01);
  EXPECT_EQ(import.up_axis, "+z");
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("units_m"), std::string::npos);
  EXPECT_NE(warnings[1].find("up_axis +z"), std::string::npos);
}

// A dog in the Zhang et al. 2018 naming (centimetres, Y up, facing +X at rest, legs down),
// trotting forward: diagonal legs swing together.
mocap::Clip ProceduralDog(double units_per_m) {
  mocap::Clip clip;
  clip.source = "dog.bvh";
  clip.fps = 60;
  clip.num_frames = 240;
  auto add = [&](const std::string& name, const std::string& parent, Eigen::Vector3d offset_m) {
    clip.skeleton.joints.push_back({name, clip.skeleton.Find(parent), offset_m * units_per_m, Eigen::Quaterniond::Identity()});
  };
  add("Hips", "", {0, 0, 0});
  add("Spine", "Hips", {0.0, 0, 0});
  add("Spine1", "Spine", {0.19, 0, 0});
  add("Neck", "Spine1", {0.22, 0.01, 0});
  add("Head", "Neck", {0.14, 0.0, 0});
  add("EndSite_Head", "Head", {0.17, 0, 0});
  for (const char* side : {"Left", "Right"}) {
    const double z = std::string(side) == "Left" ? -1 : 1;  // Y up facing +X: left is -Z
    add(std::string(side) + "Shoulder", "Spine1", {0.198, 0.037, 0.043 * z});
    add(std::string(side) + "Arm", std::string(side) + "Shoulder", {0.08, 0, 0});
    add(std::string(side) + "ForeArm", std::string(side) + "Arm", {0, -0.2, 0});
    add(std::string(side) + "Hand", std::string(side) + "ForeArm", {0, -0.25, 0});
    add("EndSite_" + std::string(side) + "Hand", std::string(side) + "Hand", {0.0, -0.117, 0});
    add(std::string(side) + "UpLeg", "Hips", {0.06, -0.077, 0.048 * z});
    add(std::string(side) + "Leg", std::string(side) + "UpLeg", {0, -0.16, 0});
    add(std::string(side) + "Foot", std::string(side) + "Leg", {0, -0.18, 0});
    add("EndSite_" + std::string(side) + "Foot", std::string(side) + "Foot", {0, -0.108, 0});
  }
  add("Tail", "Hips", {-0.03, 0.07, 0});
  const int n = clip.skeleton.size();
  for (int f = 0; f < clip.num_frames; ++f) {
    const double t = f / clip.fps, phase = 2 * M_PI * 2.0 * t;
    for (int j = 0; j < n; ++j) {
      const auto& joint = clip.skeleton.joints[j];
      Eigen::Vector3d translation = joint.rest_translation;
      if (j == 0) translation = Eigen::Vector3d(1.0 * t, 0.53, 0) * units_per_m;  // 1 m/s forward, hips 0.53 m up
      double swing = 0;
      const std::string& name = joint.name;
      if (name == "LeftArm" || name == "RightUpLeg") swing = 0.3 * std::sin(phase);
      if (name == "RightArm" || name == "LeftUpLeg") swing = -0.3 * std::sin(phase);
      clip.translations.push_back(translation);
      clip.rotations.emplace_back(Eigen::AngleAxisd(swing, Eigen::Vector3d::UnitZ()));
    }
  }
  return clip;
}

TEST(SkeletonFamilies, ADogIsFoundAndRetargetedOntoAlienGo) {
  for (auto [units, up, forward] : std::vector<std::tuple<double, const char*, const char*>>{
           {0.01, "+y", "+x"}, {1.0, "+z", "+x"}}) {
    SCOPED_TRACE(std::string(up) + forward);
    csi::testing::TempDir dir;
    mocap::Clip dog = ProceduralDog(1.0 / units);
    // The procedural dog is built Y up, facing +X; turn it as the file's axes say.
    Eigen::Matrix3d turn = mocap::FileToWorld(up, forward).transpose() * mocap::FileToWorld("+y", "+x");
    WriteBvh(dir / "dog.bvh", dog, {}, "", 1.0, turn);
    SourceClip source = LoadSourceClip(dir / "dog.bvh", "auto", "aliengo");
    EXPECT_EQ(source.map.family, "zhang2018_dog");
    EXPECT_NEAR(source.detected.units_m, units, 1e-12) << source.detected.units_name;
    EXPECT_EQ(source.detected.up_axis, up);
    robot::Robot aliengo = robot::LoadRobot(csi::testing::SourcePath("data/robots/aliengo/aliengo.yaml"), {}, false);
    RetargetedClip solved = RetargetClip(aliengo, source.map, source.clip, 50, SpacetimeOptions::WithIterations(1));
    for (const auto& g : solved.gates) EXPECT_TRUE(!g.checked || g.passed) << g.name << ": " << g.detail;
    const auto& roots = solved.motion.world_from_root;
    EXPECT_NEAR((roots.back().translation().x() - roots.front().translation().x()) / 4.0, 0.825, 0.1)
        << "the dog's 1 m/s at AlienGo's scale";
  }
}

// ---- map inference (motion/map_inference.h) ----------------------------------------------------

// The demo walk's joints as (part, side): 1 left, -1 right, 0 the middle.
const std::map<std::string, std::pair<std::string, int>> kParts = {
    {"Hips", {"pelvis", 0}},     {"LHipJoint", {"hipjoint", 1}},   {"LeftHip", {"thigh", 1}},       {"LeftKnee", {"calf", 1}},
    {"LeftAnkle", {"foot", 1}},  {"LeftToe", {"toe", 1}},          {"RHipJoint", {"hipjoint", -1}}, {"RightHip", {"thigh", -1}},
    {"RightKnee", {"calf", -1}}, {"RightAnkle", {"foot", -1}},     {"RightToe", {"toe", -1}},       {"lowerback", {"spine", 0}},
    {"Chest", {"spinemid", 0}},  {"Chest2", {"chest", 0}},         {"lowerneck", {"neck", 0}},      {"Neck", {"neckup", 0}},
    {"Head", {"head", 0}},       {"LeftCollar", {"clavicle", 1}},  {"LeftShoulder", {"upperarm", 1}},
    {"LeftElbow", {"forearm", 1}}, {"LeftWrist", {"hand", 1}},     {"RightCollar", {"clavicle", -1}},
    {"RightShoulder", {"upperarm", -1}}, {"RightElbow", {"forearm", -1}}, {"RightWrist", {"hand", -1}}};
// SMPL's own part names.
const std::map<std::string, std::string> kSmplParts = {{"thigh", "Hip"}, {"calf", "Knee"}, {"foot", "Ankle"}, {"toe", "Foot"},
                                                       {"clavicle", "Collar"}, {"upperarm", "Shoulder"}, {"forearm", "Elbow"},
                                                       {"hand", "Wrist"}, {"spine", "Spine1"}, {"spinemid", "Spine2"},
                                                       {"chest", "Spine3"}, {"neck", "Neck"}, {"head", "Head"}, {"pelvis", "Pelvis"}};

std::string Capital(std::string s) {
  s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// The demo's joints renamed in a convention none of the shipped families uses.
Rename Convention(const std::string& style, int swap = 1) {
  Rename out;
  int index = 0;
  for (const auto& [joint, part_side] : kParts) {
    const auto& [part, given_side] = part_side;
    const int side = given_side * swap;
    const std::string l = side > 0 ? "l" : "r", L = side > 0 ? "L" : "R", Left = side > 0 ? "Left" : "Right";
    std::string name;
    if (style == "suffix") name = side ? part + "_" + l : part;
    if (style == "prefix") name = side ? l + Capital(part) : Capital(part);
    if (style == "blender") name = side ? part + "." + L : part;
    if (style == "camel") name = side ? Left + Capital(part) : Capital(part);
    if (style == "lower") name = side ? (side > 0 ? "left" : "right") + part : part;
    const std::string smpl = kSmplParts.count(part) ? kSmplParts.at(part) : Capital(part);
    if (style == "smpl") name = side ? L + "_" + smpl : smpl;
    if (style == "numbered") name = "Bone" + std::to_string(100 + index);
    out[joint] = name;
    ++index;
  }
  return out;
}

double KeypointError(const SourceClip& source, const std::string& robot_name) {
  robot::Robot robot = csi::testing::LoadShippedRobot(robot_name);
  RetargetedClip solved = RetargetClip(robot, source.map, source.clip, 50, SpacetimeOptions::WithIterations(6));
  for (const auto& g : solved.gates) EXPECT_TRUE(!g.checked || g.passed) << g.name << ": " << g.detail;
  return solved.quality.keypoint_error_mean_m;
}

TEST(MapInference, SideMarkersInAnyConvention) {
  for (const char* left : {"LeftUpLeg", "lThigh", "L_Hip", "thigh.L", "hip_l", "Bip01 L Thigh", "lhipjoint", "leftthigh", "mixamorig:LeftArm"}) {
    EXPECT_EQ(SideFromName(left), 1) << left;
  }
  for (const char* right : {"RightUpLeg", "rThigh", "R_Hip", "thigh.R", "hip_r", "Bip01 R Thigh", "rfemur", "rightthigh"}) {
    EXPECT_EQ(SideFromName(right), -1) << right;
  }
  for (const char* none : {"Hips", "Spine2", "Head", "Bone104", "lowerback", "Chest"}) EXPECT_EQ(SideFromName(none), 0) << none;
}

// The demo walk under seven naming conventions no shipped family knows: --map auto infers the map
// and retargets it onto H1 and BRUCE to the keypoint error of the hand-written map (0.5 cm).
TEST(MapInference, EachNamingConventionRetargetsAsTheHandMap) {
  for (const std::string robot : {"h1", "bruce"}) {
    const double hand = KeypointError(LoadSourceClip(csi::testing::SourcePath("data/mocap/demo/walk.bvh"), "auto", robot), robot);
    for (const std::string style : {"suffix", "prefix", "blender", "camel", "lower", "smpl", "numbered"}) {
      SCOPED_TRACE(style + " on " + robot);
      csi::testing::TempDir dir;
      WriteBvh(dir / "walk.bvh", DemoWalk(), Convention(style), "", 1.0, Eigen::Matrix3d::Identity());
      SourceClip source = LoadSourceClip(dir / "walk.bvh", "auto", robot);
      EXPECT_EQ(source.map.family, "inferred");
      EXPECT_NEAR(KeypointError(source, robot), hand, 0.005);
    }
  }
}

TEST(MapInference, AnAsfAmcSkeletonIsInferredToo) {
  csi::testing::TempDir dir;
  const mocap::Clip walk = DemoWalk();
  WriteAsfAmc(dir / "01.asf", dir / "01_01.amc", walk, Convention("suffix"), Turn("+y", "+z"));
  const double hand = KeypointError(LoadSourceClip(csi::testing::SourcePath("data/mocap/demo/walk.bvh"), "auto", "h1"), "h1");
  SourceClip source = LoadSourceClip(dir / "01_01.amc", "infer", "h1", "", walk.fps);
  EXPECT_EQ(source.map.family, "inferred");
  EXPECT_NEAR(KeypointError(source, "h1"), hand, 0.005);
}

// Names that put the left leg on the right side of the rest pose: a swapped skeleton, refused.
TEST(MapInference, SwappedSidesAreCaught) {
  csi::testing::TempDir dir;
  WriteBvh(dir / "swapped.bvh", DemoWalk(), Convention("suffix", -1), "", 1.0, Eigen::Matrix3d::Identity());
  try {
    LoadSourceClip(dir / "swapped.bvh", "infer", "h1");
    ADD_FAILURE() << "a swapped skeleton was inferred";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("swapped sides"), std::string::npos) << e.what();
  }
}

// A hand (five alike fingers) and a prop (one chain) have no legs: refused, saying so.
TEST(MapInference, ASkeletonWithoutLegsIsRefused) {
  csi::testing::TempDir dir;
  std::string hand = "HIERARCHY\nROOT Wrist\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n";
  for (int f = 0; f < 5; ++f) {
    hand += "  JOINT F" + std::to_string(f) + "a\n  {\n    OFFSET " + std::to_string(f - 2) + " 0 3\n    CHANNELS 3 Zrotation Yrotation Xrotation\n";
    hand += "    JOINT F" + std::to_string(f) + "b\n    {\n      OFFSET 0 0 3\n      CHANNELS 3 Zrotation Yrotation Xrotation\n";
    hand += "      End Site\n      {\n        OFFSET 0 0 2\n      }\n    }\n  }\n";
  }
  hand += "}\nMOTION\nFrames: 2\nFrame Time: 0.02\n";
  for (int k = 0; k < 2; ++k) {  // 6 root channels and 3 for each of the 10 finger joints
    for (int v = 0; v < 6 + 30; ++v) hand += v ? " 0" : "0";
    hand += "\n";
  }
  core::WriteFileAtomically(dir / "hand.bvh", hand);
  try {
    LoadSourceClip(dir / "hand.bvh", "infer", "h1");
    ADD_FAILURE() << "a hand was taken for a human";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("no two legs"), std::string::npos) << e.what();
  }
}

// The procedural dog's joints as (part, side), for renaming it into conventions no shipped dog
// family uses; its end sites keep the reader's names (EndSite_ + the renamed parent).
Rename DogConvention(const std::string& style, int swap = 1) {
  const std::map<std::string, std::pair<std::string, int>> parts = {
      {"Hips", {"pelvis", 0}},          {"Spine", {"spine", 0}},          {"Spine1", {"chest", 0}},
      {"Neck", {"neck", 0}},            {"Head", {"head", 0}},            {"Tail", {"tail", 0}},
      {"LeftShoulder", {"scapula", 1}}, {"LeftArm", {"humerus", 1}},      {"LeftForeArm", {"radius", 1}},
      {"LeftHand", {"paw", 1}},         {"LeftUpLeg", {"femur", 1}},      {"LeftLeg", {"tibia", 1}},
      {"LeftFoot", {"hock", 1}},        {"RightShoulder", {"scapula", -1}}, {"RightArm", {"humerus", -1}},
      {"RightForeArm", {"radius", -1}}, {"RightHand", {"paw", -1}},       {"RightUpLeg", {"femur", -1}},
      {"RightLeg", {"tibia", -1}},      {"RightFoot", {"hock", -1}}};
  Rename out;
  int index = 0;
  for (const auto& [joint, part_side] : parts) {
    const int side = part_side.second * swap;
    const std::string& part = part_side.first;
    if (style == "blender") out[joint] = side ? part + (side > 0 ? ".L" : ".R") : part;
    if (style == "suffix") out[joint] = side ? part + (side > 0 ? "_l" : "_r") : part;
    if (style == "numbered") out[joint] = "Bone" + std::to_string(100 + index);
    ++index;
  }
  return out;
}

// The procedural dog under conventions no shipped dog family knows: --map auto infers the map
// onto AlienGo and retargets it as the shipped map does (keypoint error within 0.5 cm, the
// dog's 1 m/s at AlienGo's scale), whatever the names.
TEST(MapInference, ADogInAnyConventionRetargetsOntoAlienGoAsTheShippedMap) {
  csi::testing::TempDir dir;
  const mocap::Clip dog = ProceduralDog(100);
  WriteBvh(dir / "shipped.bvh", dog, {}, "", 1.0, Eigen::Matrix3d::Identity());
  const SourceClip shipped = LoadSourceClip(dir / "shipped.bvh", "auto", "aliengo");
  ASSERT_EQ(shipped.map.family, "zhang2018_dog");
  const double hand = KeypointError(shipped, "aliengo");
  robot::Robot aliengo = robot::LoadRobot(csi::testing::SourcePath("data/robots/aliengo/aliengo.yaml"), {}, false);
  for (const std::string style : {"blender", "suffix", "numbered"}) {
    SCOPED_TRACE(style);
    WriteBvh(dir / (style + ".bvh"), dog, DogConvention(style), "", 1.0, Eigen::Matrix3d::Identity());
    SourceClip source = LoadSourceClip(dir / (style + ".bvh"), "auto", "aliengo");
    EXPECT_EQ(source.map.family, "inferred");
    EXPECT_EQ(source.map.method, "quadruped");
    EXPECT_NEAR(KeypointError(source, "aliengo"), hand, 0.005);
    const RetargetedClip solved = RetargetClip(aliengo, source.map, source.clip, 50, SpacetimeOptions::WithIterations(1));
    const auto& roots = solved.motion.world_from_root;
    EXPECT_NEAR((roots.back().translation() - roots.front().translation()).norm() / 4.0, 0.825, 0.1);
  }
  const mocap::Clip read = mocap::ReadMocapFile(dir / "numbered.bvh", {});
  const QuadrupedChains chains = FindQuadrupedChains(read, "numbered.bvh");
  const Rename numbered = DogConvention("numbered");
  auto name = [&](const FoundJoint& f) { return read.skeleton.joints[f.joint].name; };
  EXPECT_EQ(name(chains.hind_hip[0]), numbered.at("LeftUpLeg")) << "left from the geometry alone";
  EXPECT_EQ(name(chains.fore_hip[1]), numbered.at("RightArm")) << "the fore hip as far above the paw as the hind hip";
  EXPECT_EQ(name(chains.neck), numbered.at("Neck"));
}

TEST(MapInference, ADogWithSwappedSidesIsCaught) {
  csi::testing::TempDir dir;
  WriteBvh(dir / "swapped.bvh", ProceduralDog(100), DogConvention("suffix", -1), "", 1.0, Eigen::Matrix3d::Identity());
  try {
    LoadSourceClip(dir / "swapped.bvh", "infer", "aliengo");
    ADD_FAILURE() << "a swapped dog was inferred";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("swapped sides"), std::string::npos) << e.what();
  }
}

// A human onto a quadruped: its arms do not stand on the floor; refused, saying so. And a human
// finder refuses a dog.
TEST(MapInference, AHumanIsNoQuadrupedAndADogNoHuman) {
  csi::testing::TempDir dir;
  WriteBvh(dir / "walk.bvh", DemoWalk(), Convention("suffix"), "", 1.0, Eigen::Matrix3d::Identity());
  try {
    LoadSourceClip(dir / "walk.bvh", "infer", "aliengo");
    ADD_FAILURE() << "a human was taken for a quadruped";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("not a quadruped"), std::string::npos) << e.what();
  }
  WriteBvh(dir / "dog.bvh", ProceduralDog(100), DogConvention("suffix"), "", 1.0, Eigen::Matrix3d::Identity());
  EXPECT_THROW(LoadSourceClip(dir / "dog.bvh", "infer", "h1"), core::FormatError);
}

// --write_map's file read back is the same map: the same motion, bit for bit (a human on BRUCE,
// a dog on AlienGo).
TEST(MapInference, TheWrittenMapReadsBackAsTheSameMap) {
  for (const std::string robot_name : {"bruce", "aliengo"}) {
    SCOPED_TRACE(robot_name);
    csi::testing::TempDir dir;
    const bool dog = robot_name == "aliengo";
    WriteBvh(dir / "clip.bvh", dog ? ProceduralDog(100) : DemoWalk(), dog ? DogConvention("blender") : Convention("blender"), "", 1.0,
             Eigen::Matrix3d::Identity());
    SourceClip inferred = LoadSourceClip(dir / "clip.bvh", "infer", robot_name);
    WriteSkeletonMap(inferred.map, dir / "map.yaml", inferred.evidence);
    const std::string text = core::ReadFile(dir / "map.yaml");
    EXPECT_NE(text.find(dog ? "# as LeftArm: 3 joints above the fore leg's tip" : "# as LeftUpLeg: start of the two long leg segments"),
              std::string::npos)
        << text;
    SourceClip reread = LoadSourceClip(dir / "clip.bvh", dir / "map.yaml", robot_name);
    robot::Robot robot = csi::testing::LoadShippedRobot(robot_name);
    RetargetedClip a = RetargetClip(robot, inferred.map, inferred.clip, 50, SpacetimeOptions::WithIterations(6));
    RetargetedClip b = RetargetClip(robot, reread.map, reread.clip, 50, SpacetimeOptions::WithIterations(6));
    ASSERT_EQ(a.motion.num_frames(), b.motion.num_frames());
    for (int f = 0; f < a.motion.num_frames(); ++f) {
      ASSERT_TRUE(a.motion.q[f] == b.motion.q[f]) << "frame " << f;
      ASSERT_TRUE(a.motion.world_from_root[f].matrix() == b.motion.world_from_root[f].matrix()) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace csi::motion
