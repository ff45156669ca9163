#include "retarget/retarget.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "core/error.h"
#include "core/log.h"
#include "core/options.h"
#include "formats/artifact.h"
#include "mocap/mocap_io.h"
#include "motion/interop.h"
#include "motion/map_inference.h"
#include "motion/retarget_clip.h"

namespace csi::retarget {
using namespace motion;  // the retargeting algorithms live one layer down

void Options::Register(CLI::App& app) {
  app.add_option("input", input,
                 "mocap clip (.bvh, .fbx, .amc, keypoint .txt), or a robot motion to import "
                 "(AMP_for_hardware / motion_imitation .json)")
      ->required();
  app.add_option("--robot", robot, "robot .yaml (or .urdf with its .yaml beside it)")->required();
  app.add_option("--map", map,
                 "skeleton map .yaml; auto: the shipped map (data/maps/) of the robot that fits the clip's joints, else one inferred "
                 "from the skeleton; infer: the inferred map");
  app.add_option("--write_map", write_map, "also write the map used (shipped or inferred) as a map file, for review and --map");
  app.add_flag("--accept_quality_warnings", accept_quality_warnings,
               "write the motion even when a quality gate fails (meta.json lists them under quality_warnings)");
  app.add_option("-o,--output", output, "motion .npz to write")->required();
  core::AddPackagePathOption(app, &package_paths);
  app.add_option("--asf", asf, "ASF skeleton of an AMC clip (default SUBJECT.asf beside it)");
  app.add_option("--fps", fps, "output frame rate");
  app.add_option("--start", start_s, "crop start, seconds");
  app.add_option("--end", end_s, "crop end, seconds (negative: the clip's end)");
  app.add_option("--iterations", spacetime.iterations, "spacetime Levenberg-Marquardt iterations per pass");
  app.add_option("--contact_height", spacetime.contact_height,
                 "humanoid feet lower than this (m, and slower than --contact_speed) are held in contact; "
                 "lower it for small steps on a small robot");
  app.add_option("--contact_speed", spacetime.contact_speed, "m/s: the contact speed threshold");
  app.add_option("--amp_json", amp_json, "also write the motion as AMP_for_hardware JSON");
  app.add_option("--motion_imitation_json", motion_imitation_json, "also write the motion as motion_imitation JSON");
}

void Options::Check() const {
  if (!(fps > 0 && fps <= 1000)) throw core::UsageError("--fps " + std::to_string(fps) + " is out of range", "use 1..1000");
  if (start_s < 0) throw core::UsageError("--start " + std::to_string(start_s) + " is negative");
  if (end_s >= 0 && end_s <= start_s) {
    throw core::UsageError("--end " + std::to_string(end_s) + " is not after --start " + std::to_string(start_s));
  }
  if (spacetime.iterations < 1) {
    throw core::UsageError("--iterations must be at least 1, got " + std::to_string(spacetime.iterations));
  }
  const std::string contact = motion::ContactThresholdProblem(spacetime);
  if (!contact.empty()) throw core::UsageError("--" + contact, "the defaults are 0.03 m and 0.5 m/s");
  if (output.size() < 4 || output.substr(output.size() - 4) != ".npz") {
    throw core::UsageError("output '" + output + "' must end in .npz");
  }
}

namespace {

// AMP_for_hardware and motion_imitation motions are JSON whatever their extension (.txt).
bool IsJsonMotion(const std::string& path) {
  std::ifstream in(path);
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  return c == '{';
}

// Another framework's robot motion (same robot, yaml joint order) as a motion artifact.
void ImportMotion(const Options& options, const robot::Robot& robot) {
  FramesJson frames = ReadFramesJson(options.input);
  RobotMotion motion = ResampleMotion(MotionFromFramesJson(robot, frames, options.input), options.fps);
  Quality quality;
  MeasureQuality(robot, motion, FootSolePoints(robot), &quality);
  core::LogInfo("imported ", frames.frames.rows(), " frames at ", 1.0 / frames.frame_duration_s, " fps -> ",
                motion.num_frames(), " at ", options.fps, " fps; foot penetration max ",
                quality.foot_penetration_max_m * 100, " cm, joint-limit violations ", quality.joint_limit_violations);
  formats::Artifact artifact = MotionArtifact(robot, motion, quality);
  artifact.meta()["source"] = options.input;
  artifact.meta()["map"] = "imported";
  artifact.AddInput(options.input);
  artifact.AddInput(robot.config.yaml_path.empty() ? robot.config.urdf : robot.config.yaml_path);
  formats::WriteArtifact(options.output, artifact);
  std::printf("%s\n", options.output.c_str());
}

}  // namespace

void Run(const Options& options) {
  options.Check();
  core::LogHeading("loading");
  robot::Robot robot = robot::LoadRobot(options.robot, options.package_paths, false);
  if (IsJsonMotion(options.input)) {
    ImportMotion(options, robot);
    return;
  }
  SourceClip source = LoadSourceClip(options.input, options.map, robot.config.name, options.asf);
  mocap::Clip& clip = source.clip;
  const SkeletonMap& map = source.map;
  core::LogInfo("'", options.input, "': ", clip.skeleton.size(), " joints, ", clip.num_frames, " frames at ", clip.fps,
                " fps");
  int first = mocap::FrameAtSeconds(options.start_s, clip.fps);
  int last = options.end_s < 0 ? clip.num_frames - 1 : mocap::FrameAtSeconds(options.end_s, clip.fps);
  if (first >= clip.num_frames || last >= clip.num_frames) {
    throw core::UsageError("crop " + std::to_string(options.start_s) + " s to " + std::to_string(options.end_s) +
                               " s is outside the clip (" + std::to_string(clip.duration_s()) + " s)",
                           "pass --start/--end within the clip");
  }
  clip = mocap::Crop(clip, first, last);

  core::LogHeading(map.method == "humanoid" ? "spacetime inverse kinematics" : "quadruped inverse kinematics");
  auto start = std::chrono::steady_clock::now();
  RetargetedClip solved = RetargetClip(robot, map, clip, options.fps, options.spacetime);
  const Quality& quality = solved.quality;
  const RobotMotion& motion = solved.motion;
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  core::LogInfo("scale ", solved.targets.scale, ", source floor at ", solved.targets.source_floor_m, " m; solved ",
                motion.num_frames(), " frames in ", seconds, " s (", motion.num_frames() / seconds, " frames/s)");
  core::LogHeading("quality");
  core::LogInfo("keypoint error mean ", quality.keypoint_error_mean_m * 100, " cm, max ",
                quality.keypoint_error_max_m * 100, " cm");
  core::LogInfo("joint-limit violations ", quality.joint_limit_violations, ", foot penetration max ",
                quality.foot_penetration_max_m * 100, " cm, foot sliding ", quality.foot_sliding_mean_m_s,
                " m/s, contact ", quality.contact_fraction * 100, " %, jerk ", quality.jerk_mean_rad_s3, " rad/s^3");
  std::string failed_details;
  nlohmann::json gates = nlohmann::json::array();
  for (const auto& g : solved.gates) {
    gates.push_back(g.ToJson());
    const char* verdict = !g.checked ? "not checked" : g.passed ? "passed" : "FAILED";
    core::LogInfo("gate ", g.name, ": ", verdict, " (", g.detail, "; ", g.threshold, ")");
    if (g.checked && !g.passed) failed_details += (failed_details.empty() ? "" : "; ") + g.name + ": " + g.detail;
  }
  const std::string failed = FailedGates(solved.gates);
  if (!failed.empty() && !options.accept_quality_warnings) {
    throw core::FormatError("quality gate failed for '" + options.input + "' with map '" + map.name + "': " +
                                failed_details,
                            "check the map's axes, units and left/right joints (csi-inspect " + options.input +
                                "); --accept_quality_warnings writes the motion anyway, marked" +
                                (map.family == "inferred" ? ", and --write_map FILE the inferred map to review" : ""));
  }
  if (!failed.empty()) core::LogWarning("writing '", options.output, "' with failed quality gates: ", failed);

  formats::Artifact artifact = MotionArtifact(robot, motion, quality);
  artifact.meta()["source"] = options.input;
  artifact.meta()["map"] = map.name;
  artifact.meta()["skeleton_family"] = map.family;
  artifact.meta()["map_inferred"] = map.family == "inferred";
  artifact.meta()["scale"] = solved.targets.scale;
  artifact.meta()["source_frame"] = {{"units_m", source.import.units_m},
                                     {"up_axis", source.import.up_axis},
                                     {"forward_axis", source.import.forward_axis},
                                     {"detected_units_m", source.detected.units_m},
                                     {"detected_up_axis", source.detected.up_axis},
                                     {"detected_forward_axis", source.detected.forward_axis},
                                     {"warnings", source.warnings}};
  artifact.meta()["quality"]["gates"] = gates;
  std::vector<std::string> failed_list;
  for (const auto& g : solved.gates)
    if (g.checked && !g.passed) failed_list.push_back(g.name);
  artifact.meta()["quality_warnings"] = failed_list;
  artifact.AddInput(options.input);
  if (!options.asf.empty()) artifact.AddInput(options.asf);
  if (map.family != "inferred") artifact.AddInput(map.path);
  artifact.AddInput(robot.config.yaml_path.empty() ? robot.config.urdf : robot.config.yaml_path);
  artifact.AddInput(robot.config.urdf);
  formats::WriteArtifact(options.output, artifact);
  std::printf("%s\n", options.output.c_str());
  if (!options.write_map.empty()) {
    motion::WriteSkeletonMap(map, options.write_map, source.evidence);
    std::printf("%s\n", options.write_map.c_str());
  }
  if (!options.amp_json.empty()) {
    WriteFramesJson(options.amp_json, robot, artifact, FramesLayout::kAmpForHardware);
    std::printf("%s\n", options.amp_json.c_str());
  }
  if (!options.motion_imitation_json.empty()) {
    WriteFramesJson(options.motion_imitation_json, robot, artifact, FramesLayout::kMotionImitation);
    std::printf("%s\n", options.motion_imitation_json.c_str());
  }
}

}  // namespace csi::retarget
