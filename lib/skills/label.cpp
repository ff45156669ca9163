#include "skills/label.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/options.h"
#include "mocap/mocap_io.h"
#include "motion/interop.h"
#include "motion/quadruped_ik.h"
#include "motion/robot_motion.h"
#include "motion/retarget_clip.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"
#include "skills/cmu_index.h"
#include "skills/manifest.h"

namespace csi::skills {
namespace fs = std::filesystem;
namespace {

std::string Where(const Manifest& manifest, const ManifestEntry& e) {
  return manifest.path + ":" + std::to_string(e.line) + " (clip '" + e.name + "')";
}

// Frames [first, last] of a motion; FormatError naming the manifest entry when out of range.
motion::RobotMotion CropMotion(const motion::RobotMotion& m, int first, int last, const std::string& where) {
  if (first < 0 || last >= m.num_frames() || first > last) {
    throw core::FormatError(where + ": crop frames [" + std::to_string(first) + ", " + std::to_string(last) +
                                "] are outside the clip's " + std::to_string(m.num_frames()) + " frames (" +
                                std::to_string((m.num_frames() - 1) / m.fps) + " s)",
                            "crop within the clip; end -1 means its last frame");
  }
  motion::RobotMotion out;
  out.fps = m.fps;
  out.world_from_root.assign(m.world_from_root.begin() + first, m.world_from_root.begin() + last + 1);
  out.q.assign(m.q.begin() + first, m.q.begin() + last + 1);
  return out;
}

// Whether a source is a framework's JSON motion ({"Frames": ...}) rather than mocap: it opens
// with '{' (motion_imitation's keypoint text and BVH never do).
bool IsFramesJson(const std::string& path) {
  std::ifstream in(path);
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  return in && c == '{';
}

// The source's frame range for an entry at rate `fps`.
std::pair<int, int> CropRange(const ManifestEntry& e, double fps, int frames) {
  if (e.start_frame >= 0 || e.end_frame >= 0) {
    return {std::max(0, e.start_frame), e.end_frame < 0 ? frames - 1 : e.end_frame};
  }
  int first = mocap::FrameAtSeconds(e.start_s, fps);
  int last = e.end_s < 0 ? frames - 1 : mocap::FrameAtSeconds(e.end_s, fps);
  return {first, last};
}

motion::RobotMotion LoadEntry(const Manifest& manifest, const ManifestEntry& e, const robot::Robot& robot) {
  const std::string where = Where(manifest, e);
  if (!core::FileExists(e.source)) {
    throw core::InputError(where + ": source '" + e.source + "' not found",
                           "third-party mocap goes to the --data_dir (make data downloads it)");
  }
  if (fs::path(e.source).extension() == ".npz") {
    formats::Artifact artifact = formats::ReadArtifact(e.source, "motion");
    std::string robot_name = artifact.meta().value("robot", std::string());
    if (robot_name != robot.config.name) {
      throw core::FormatError(where + ": motion '" + e.source + "' is for robot '" + robot_name + "', the manifest's is '" +
                                  robot.config.name + "'",
                              "a dataset holds clips of one robot");
    }
    motion::RobotMotion m = motion::MotionFromArtifact(robot, artifact);
    auto [first, last] = CropRange(e, m.fps, m.num_frames());
    return motion::ResampleMotion(CropMotion(m, first, last, where), manifest.fps);
  }
  if (e.map.empty() && IsFramesJson(e.source)) {
    // A robot motion of AMP_for_hardware or motion_imitation, in the robot yaml's joint order.
    motion::RobotMotion m = motion::MotionFromFramesJson(robot, motion::ReadFramesJson(e.source), e.source);
    auto [first, last] = CropRange(e, m.fps, m.num_frames());
    return motion::ResampleMotion(CropMotion(m, first, last, where), manifest.fps);
  }
  motion::SourceClip source = motion::LoadSourceClip(e.source, e.map, robot.config.name, e.asf, e.amc_fps);
  mocap::Clip& clip = source.clip;
  auto [first, last] = CropRange(e, clip.fps, clip.num_frames);
  if (first < 0 || last >= clip.num_frames || first > last) {
    throw core::FormatError(where + ": crop frames [" + std::to_string(first) + ", " + std::to_string(last) +
                                "] are outside the clip's " + std::to_string(clip.num_frames) + " frames (" +
                                std::to_string(clip.duration_s()) + " s)",
                            "crop within the clip; end -1 means its last frame");
  }
  motion::SpacetimeOptions spacetime;
  if (e.contact_height > 0) spacetime.contact_height = e.contact_height;
  if (e.contact_speed > 0) spacetime.contact_speed = e.contact_speed;
  motion::RetargetedClip solved =
      motion::RetargetClip(robot, source.map, mocap::Crop(clip, first, last), manifest.fps, spacetime);
  const std::string failed = motion::FailedGates(solved.gates);
  if (!failed.empty()) {
    std::string details;
    for (const auto& g : solved.gates)
      if (g.checked && !g.passed) details += "; " + g.name + ": " + g.detail;
    if (!e.accept_quality_warnings) {
      throw core::FormatError(where + ": quality gate failed for '" + e.source + "' with map '" + source.map.name + "'" +
                                  details,
                              "check the map (csi-retarget shows every gate); accept_quality_warnings: true keeps the clip");
    }
    core::LogWarning(where, ": keeping '", e.source, "' with failed quality gates", details);
  }
  return solved.motion;
}

struct Clip {
  std::string name, source, label;
  bool loop = false, mirrored = false, reversed = false;
  motion::RobotMotion motion;
};

struct Label {
  std::string name;
  std::vector<std::string> captions;
  int clips = 0;
  double duration_s = 0.0;
};

}  // namespace

void Options::Register(CLI::App& app) {
  app.add_option("manifest", manifest, "skill manifest .yaml (data/skills/)")->required();
  app.add_option("-o,--output", output, "dataset .npz to write")->required();
  app.add_option("--data_dir", data_dir, "directory that {data_dir} in sources stands for");
  app.add_option("--suggest_captions", suggest_captions,
                 "CMU index (cmu_index.csv): captions for clips named SUBJECT_TRIAL that give none");
  core::AddPackagePathOption(app, &package_paths);
}

void Options::Check() const {
  if (output.size() < 4 || output.substr(output.size() - 4) != ".npz") {
    throw core::UsageError("output '" + output + "' must end in .npz");
  }
}

formats::Artifact BuildDataset(const Options& options) {
  options.Check();
  Manifest manifest = LoadManifest(options.manifest, options.data_dir);
  robot::Robot robot = robot::LoadRobot(manifest.robot, options.package_paths, false);
  CmuIndex index;
  if (!options.suggest_captions.empty()) index = CmuIndex::Load(options.suggest_captions);

  std::vector<Clip> clips;
  std::vector<Label> labels;
  auto label_of = [&](const std::string& name, std::vector<std::string> captions, const std::string& where) -> Label& {
    for (Label& l : labels) {
      if (l.name != name) continue;
      if (!captions.empty() && captions != l.captions) {
        throw core::FormatError(where + ": label '" + name + "' was given other captions before (\"" + l.captions.front() +
                                    "\" vs \"" + captions.front() + "\")",
                                "give a label's captions once, or the same list each time");
      }
      return l;
    }
    if (captions.empty()) captions = {name};
    labels.push_back({name, captions, 0, 0.0});
    return labels.back();
  };

  core::LogHeading("clips");
  for (const ManifestEntry& e : manifest.clips) {
    // A suggested caption never conflicts: it starts a new label's list or joins an existing one.
    std::string suggestion = e.captions.empty() && index.size() > 0 ? index.DescriptionForFile(e.source) : "";
    if (!suggestion.empty()) core::LogInfo("suggested caption for '", e.name, "' from the CMU index: \"", suggestion, "\"");
    bool known = std::any_of(labels.begin(), labels.end(), [&](const Label& l) { return l.name == e.label; });
    std::vector<std::string> captions = e.captions;
    if (captions.empty() && !suggestion.empty() && !known) captions = {suggestion};
    Label& label = label_of(e.label, captions, Where(manifest, e));
    if (!suggestion.empty() && std::find(label.captions.begin(), label.captions.end(), suggestion) == label.captions.end()) {
      label.captions.push_back(suggestion);
    }
    motion::RobotMotion m = LoadEntry(manifest, e, robot);
    if (e.reverse) {
      std::reverse(m.world_from_root.begin(), m.world_from_root.end());
      std::reverse(m.q.begin(), m.q.end());
    }
    core::LogInfo(e.name, ": ", m.num_frames(), " frames -> '", e.label, "'");
    label.clips += 1;
    label.duration_s += (m.num_frames() - 1) / manifest.fps;
    clips.push_back({e.name, e.source, e.label, e.loop, false, e.reverse, m});
    if (!e.mirror_label.empty()) {
      Label& mirror = label_of(e.mirror_label, e.mirror_captions, Where(manifest, e));
      mirror.clips += 1;
      mirror.duration_s += (m.num_frames() - 1) / manifest.fps;
      clips.push_back({e.name + "_mirrored", e.source, e.mirror_label, e.loop, true, e.reverse,
                       motion::MirrorMotion(robot, m)});
    }
  }

  core::LogHeading("dataset");
  formats::Artifact dataset("dataset");
  std::map<std::string, std::vector<double>> doubles;
  std::vector<bool> contacts;
  std::vector<int64_t> starts, lengths;
  std::vector<int32_t> clip_labels;
  std::vector<bool> loops;
  const char* kFrameFields[] = {"root_pos", "root_quat", "joint_pos", "joint_vel", "root_lin_vel", "root_ang_vel", "ee_pos"};
  int64_t frames = 0;
  nlohmann::json clip_meta = nlohmann::json::array();
  for (const Clip& c : clips) {
    motion::Quality quality;
    formats::Artifact a = motion::MotionArtifact(robot, c.motion, quality);
    for (const char* field : kFrameFields) {
      auto v = a.Get(field).Values<double>();
      doubles[field].insert(doubles[field].end(), v.begin(), v.end());
    }
    auto contact = a.Get("foot_contact").Values<bool>();
    contacts.insert(contacts.end(), contact.begin(), contact.end());
    starts.push_back(frames);
    lengths.push_back(c.motion.num_frames());
    frames += c.motion.num_frames();
    int label_index = 0;
    while (labels[label_index].name != c.label) ++label_index;
    clip_labels.push_back(label_index);
    loops.push_back(c.loop);
    clip_meta.push_back({{"name", c.name}, {"source", c.source}, {"label", c.label}, {"mirrored", c.mirrored},
                         {"reversed", c.reversed}, {"frames", c.motion.num_frames()}});
    if (!c.mirrored) dataset.AddInput(c.source);
  }
  const int64_t nq = robot.model.nq();
  const int64_t ne = static_cast<int64_t>(robot.config.end_effectors.size());
  const int64_t nf = static_cast<int64_t>(robot.config.feet.size());
  const int64_t n_clips = static_cast<int64_t>(clips.size());
  dataset.Set("root_pos", formats::Array::From<double>({frames, 3}, doubles["root_pos"]));
  dataset.Set("root_quat", formats::Array::From<double>({frames, 4}, doubles["root_quat"]));
  dataset.Set("joint_pos", formats::Array::From<double>({frames, nq}, doubles["joint_pos"]));
  dataset.Set("joint_vel", formats::Array::From<double>({frames, nq}, doubles["joint_vel"]));
  dataset.Set("root_lin_vel", formats::Array::From<double>({frames, 3}, doubles["root_lin_vel"]));
  dataset.Set("root_ang_vel", formats::Array::From<double>({frames, 3}, doubles["root_ang_vel"]));
  dataset.Set("ee_pos", formats::Array::From<double>({frames, ne, 3}, doubles["ee_pos"]));
  dataset.Set("foot_contact", formats::Array::From<bool>({frames, nf}, contacts));
  dataset.Set("clip_start", formats::Array::From<int64_t>({n_clips}, starts));
  dataset.Set("clip_length", formats::Array::From<int64_t>({n_clips}, lengths));
  dataset.Set("clip_label", formats::Array::From<int32_t>({n_clips}, clip_labels));
  dataset.Set("clip_loop", formats::Array::From<bool>({n_clips}, loops));
  nlohmann::json& meta = dataset.meta();
  meta["fps"] = manifest.fps;
  motion::WriteRobotMeta(robot, &meta);
  meta["labels"] = nlohmann::json::array();
  for (const Label& l : labels) {
    meta["labels"].push_back({{"name", l.name}, {"captions", l.captions}, {"clips", l.clips}, {"duration_s", l.duration_s}});
    core::LogInfo(l.name, ": ", l.clips, " clip(s), ", l.duration_s, " s, \"", l.captions.front(), "\"");
  }
  meta["clips"] = clip_meta;
  dataset.AddInput(options.manifest);
  dataset.AddInput(manifest.robot);
  return dataset;
}

void Run(const Options& options) {
  formats::Artifact dataset = BuildDataset(options);
  formats::WriteArtifact(options.output, dataset);
  std::printf("%s\n", options.output.c_str());
}

}  // namespace csi::skills
