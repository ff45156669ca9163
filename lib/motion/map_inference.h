// A skeleton map inferred for a skeleton that no shipped family fits (`--map infer`, and
// `--map auto` when none fits). Humans: the hierarchy and rest pose find the pelvis, the spine
// up to the chest, the head and each side's hip-knee-ankle-toe and shoulder-elbow-wrist chains.
// Quadrupeds: the hind and fore leg pairs, the spine between them and the neck. The names are
// evidence (side markers and part words) that must not contradict the geometry. The map is the
// robot's shipped template map (lafan1_ROBOT.yaml for a humanoid, zhang2018_dog_ROBOT.yaml for
// a quadruped) with each of its source joints replaced by the joint found for the same role, so
// every robot with a template gets inference.
#pragma once

#include <string>
#include <vector>

#include "mocap/clip.h"
#include "motion/skeleton_map.h"

namespace csi::motion {

// What a joint's name says about its side: +1 left, -1 right, 0 nothing. Markers: the words
// left/right, or l/r as a prefix or suffix set off by case or a separator (`LeftUpLeg`,
// `lThigh`, `L_Hip`, `thigh.R`, `hip_l`, `Bip01 L Thigh`).
int SideFromName(const std::string& name);

struct FoundJoint {
  int joint = -1;        // index in the skeleton; -1: the skeleton has none (a toe, a head)
  std::string evidence;  // why this joint: the topology, the geometry, the name
};

struct HumanChains {
  FoundJoint pelvis, chest, head;
  // [0] left, [1] right: hip, knee, ankle, toe, toe end, shoulder, elbow, hand.
  FoundJoint hip[2], knee[2], ankle[2], toe[2], toe_end[2], shoulder[2], elbow[2], hand[2];
  std::string up_axis;  // the file axis from the feet to the chest (frame 0, or the rest pose where it agrees)
};

// The chains of a human skeleton, from its hierarchy, its segment lengths and its pose (frame 0
// gives up, forward and sides; the rest pose instead where it stands the same way up, a T-pose
// being the cleaner). FormatError (exit 4) saying what is missing when the skeleton has no two
// legs under a pelvis (a hand, a prop) or does not stand upright (a quadruped), or when a name
// contradicts the side its geometry gives (`LeftUpLeg` on the right: a swapped skeleton).
HumanChains FindHumanChains(const mocap::Clip& file_clip, const std::string& source);

// The chains of a quadruped skeleton: two pairs of legs (the hind pair nearest the root, the
// fore pair the longest other), the spine between their branching joints and the neck, read in
// frame 0 (or the rest pose where it stands the same way up). FormatError (exit 4) saying what
// is missing when there are not four legs, when the skeleton does not stand on them (a human:
// its "fore feet" are hands above the floor, its spine upright), or when a name contradicts the
// side its geometry gives.
struct QuadrupedChains {
  FoundJoint pelvis, chest, neck, head;
  // [0] left, [1] right. The hip is where the leg leaves the body (the robot's hip follows it),
  // the toe the leg's tip (the robot's foot follows it relative to the hip).
  FoundJoint hind_hip[2], hind_toe[2], fore_hip[2], fore_toe[2];
  std::string up_axis;  // the file axis from the feet to the spine, in the pose the sides are read in
};
QuadrupedChains FindQuadrupedChains(const mocap::Clip& file_clip, const std::string& source);

// The template's map with its source joints replaced by the chains' joints; `name`, `family`
// and `path` say it was inferred. Keypoints whose role the skeleton lacks (no toe, no arm) are
// dropped. `evidence` (optional) receives one line per source joint used, for --write_map.
SkeletonMap InferHumanMap(const HumanChains& chains, const mocap::Skeleton& skeleton, const SkeletonMap& template_map,
                          std::vector<std::pair<std::string, std::string>>* evidence = nullptr);

// The quadruped template's map (zhang2018_dog_ROBOT.yaml) with its legs, root and floor joints
// taken from the chains. The template's units and axes are dropped: the data gives them.
SkeletonMap InferQuadrupedMap(const QuadrupedChains& chains, const mocap::Skeleton& skeleton, const SkeletonMap& template_map,
                              std::vector<std::pair<std::string, std::string>>* evidence = nullptr);

// The robot's template for inference: data/maps/lafan1_ROBOT.yaml (humanoids), else
// data/maps/zhang2018_dog_ROBOT.yaml (quadrupeds). FormatError when the robot has neither.
SkeletonMap InferenceTemplate(const std::string& robot);

// The clip's inferred map for `robot`: the template's kind of chains (human or quadruped), then
// the map; the clip as read (file units and axes).
SkeletonMap InferMap(const mocap::Clip& file_clip, const std::string& robot, const std::string& source,
                     std::vector<std::pair<std::string, std::string>>* evidence = nullptr);

// Writes `map` as a map file LoadSkeletonMap reads back to the same map; `comments` (source
// joint -> evidence) become a comment beside each keypoint. Atomic (NAME.tmp, renamed).
void WriteSkeletonMap(const SkeletonMap& map, const std::string& path,
                      const std::vector<std::pair<std::string, std::string>>& comments = {});

}  // namespace csi::motion
