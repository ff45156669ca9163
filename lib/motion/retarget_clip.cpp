#include "motion/retarget_clip.h"

#include "core/error.h"
#include "core/log.h"
#include "mocap/mocap_io.h"
#include "motion/map_choice.h"
#include "motion/map_inference.h"
#include "motion/quadruped_ik.h"
#include "motion/spacetime_ik.h"

namespace csi::motion {

namespace {

// `--map auto`: the shipped map that fits, else one inferred from the skeleton; when neither,
// the shipped maps' refusal (which joints each family lacks) with the inference's reason.
SkeletonMap ChooseShippedOrInferred(SourceClip& source, const std::string& robot_name, const std::string& path) {
  try {
    return ChooseMap(source.clip.skeleton, robot_name, path);
  } catch (const core::FormatError& shipped) {
    try {
      SkeletonMap map = InferMap(source.clip, robot_name, path, &source.evidence);
      core::LogWarning("'", path, "': no shipped map fits; using a map inferred from the skeleton (--write_map FILE writes it for review)");
      return map;
    } catch (const core::FormatError& inferred) {
      throw core::FormatError(std::string(shipped.what()) + "; nor could one be inferred: " + inferred.what(), shipped.hint());
    }
  }
}

}  // namespace

SourceClip LoadSourceClip(const std::string& path, const std::string& map_path, const std::string& robot_name,
                          const std::string& asf, double amc_fps) {
  SourceClip source;
  mocap::ImportOptions read;
  read.asf_path = asf;
  const bool infer = map_path == "infer";
  const bool automatic = map_path.empty() || map_path == "auto" || infer;
  if (!automatic) source.map = LoadSkeletonMap(map_path);
  read.amc_fps = amc_fps > 0 ? amc_fps : automatic ? read.amc_fps : source.map.import.amc_fps;
  source.clip = mocap::ReadMocapFile(path, read);
  if (automatic) {
    source.map = infer ? InferMap(source.clip, robot_name, path, &source.evidence) : ChooseShippedOrInferred(source, robot_name, path);
    core::LogInfo("'", path, "': skeleton family ", source.map.family, ", map ", source.map.path);
    for (const auto& [joint, why] : source.evidence) core::LogInfo("  map ", joint.empty() ? "" : joint + ": ", why);
    if (amc_fps <= 0 && source.map.import.amc_fps != read.amc_fps) {  // the map's rate for files that carry none
      read.amc_fps = source.map.import.amc_fps;
      source.clip = mocap::ReadMocapFile(path, read);
    }
  }
  source.detected = DetectSourceFrame(source.clip, source.map);
  source.import = ResolveImport(source.map, source.detected, path, &source.warnings);
  source.import.asf_path = asf;
  source.import.amc_fps = read.amc_fps;
  core::LogInfo("units ", source.import.units_m, " m (the data: ", source.detected.units_name, ", a leg of ",
                source.detected.leg_length, " units), up ",
                source.import.up_axis, ", forward ", source.import.forward_axis);
  mocap::ConvertToWorld(source.import.units_m, source.import.up_axis, source.import.forward_axis, &source.clip);
  return source;
}

RetargetedClip RetargetClip(const robot::Robot& robot, const SkeletonMap& map, const mocap::Clip& clip, double fps,
                            const SpacetimeOptions& spacetime) {
  RetargetedClip out;
  out.targets = ComputeTargets(mocap::Resample(clip, fps), robot, map);
  if (map.method == "humanoid") {
    out.motion = SolveSpacetimeIk(robot, map, out.targets, fps, spacetime, &out.quality);
  } else {
    out.motion = SolveQuadrupedIk(robot, map, out.targets, fps, QuadrupedOptions(), &out.quality);
  }
  out.gates = CheckQualityGates(robot, out.motion, out.targets);
  return out;
}

}  // namespace csi::motion
