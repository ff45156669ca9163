#include "inspect/inspect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "core/log.h"
#include "core/options.h"
#include "deploy/onnx_summary.h"
#include "formats/artifact.h"
#include "formats/checkpoint_header.h"
#include "formats/schema.h"
#include "mocap/mocap_io.h"
#include "motion/map_choice.h"
#include "motion/map_inference.h"
#include "motion/source_frame.h"
#include "robot/kinematics.h"
#include "robot/robot_config.h"

namespace csi::inspect {
namespace fs = std::filesystem;
namespace {

void PrintTree(const robot::RobotModel& model, int link, int depth) {
  const robot::Link& l = model.links()[link];
  std::string indent(2 * depth, ' ');
  if (l.parent_joint >= 0) {
    const robot::Joint& j = model.joints()[l.parent_joint];
    std::printf("%s%s --[%s %s", indent.c_str(), model.links()[j.parent_link].name.c_str(), JointTypeName(j.type),
                j.name.c_str());
    if (j.q_idx >= 0) std::printf(" q%d axis (%.3g %.3g %.3g)", j.q_idx, j.axis.x(), j.axis.y(), j.axis.z());
    std::printf("]--> %s  %.3f kg\n", l.name.c_str(), l.inertial.mass);
  } else {
    std::printf("%s  %.3f kg (root)\n", l.name.c_str(), l.inertial.mass);
  }
  for (const robot::Joint& j : model.joints())
    if (j.parent_link == link) PrintTree(model, j.child_link, depth + 1);
}

void InspectRobot(const Options& options) {
  robot::Robot robot = robot::LoadRobot(options.path, options.package_paths, !options.skip_meshes);
  const robot::RobotModel& model = robot.model;
  std::printf("robot %s  (%s)\n", model.name().c_str(), robot.config.urdf.c_str());
  std::printf("links %zu  joints %zu  dof %d  floating base %s  mass %.3f kg\n", model.links().size(),
              model.joints().size(), model.nq(), model.floating_base() ? "yes" : "no", model.TotalMass());
  std::printf("\nkinematic tree\n");
  PrintTree(model, 0, 0);
  std::printf("\n%-3s %-28s %-10s %9s %9s %8s %8s %7s %7s %8s\n", "q", "joint", "type", "lower", "upper", "effort",
              "vel", "kp", "kd", "default");
  for (int i = 0; i < model.nq(); ++i) {
    const robot::Joint& j = model.actuated_joint(i);
    const robot::JointConfig& c = robot.config.joints[i];
    std::printf("%-3d %-28s %-10s %9.3f %9.3f %8.2f %8.2f %7.1f %7.2f %8.3f\n", i, j.name.c_str(),
                JointTypeName(j.type), j.limits.lower, j.limits.upper, j.limits.effort, j.limits.velocity, c.kp, c.kd,
                c.default_pos);
  }
  robot::RobotData data(model);
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  ForwardKinematics(model, data, root, robot.DefaultPose());
  Eigen::Vector3d lower, upper;
  if (GeometryBounds(model, data, &lower, &upper)) {
    std::printf("\ndefault pose bounds  x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f]  height %.3f m\n", lower.x(),
                upper.x(), lower.y(), upper.y(), lower.z(), upper.z(), upper.z() - lower.z());
  }
  std::printf("\njoint frames in the default pose (root frame)\n");
  for (int i = 0; i < model.nq(); ++i) {
    const robot::Joint& j = model.actuated_joint(i);
    int idx = model.FindJoint(j.name);
    Eigen::Vector3d p = data.world_from_joint[idx].translation();
    Eigen::Vector3d a = data.world_from_joint[idx].linear() * j.axis;
    std::printf("  %-28s at (%7.4f, %7.4f, %7.4f)  axis (%6.3f, %6.3f, %6.3f)\n", j.name.c_str(), p.x(), p.y(), p.z(),
                a.x(), a.y(), a.z());
  }
  if (!robot.config.end_effectors.empty()) {
    std::printf("\nend-effectors (default pose, root frame)\n");
    for (const auto& ee : robot.config.end_effectors) {
      Eigen::Vector3d p = data.world_from_link[model.FindLink(ee.link)] * ee.offset_in_link;
      bool foot = std::count(robot.config.feet.begin(), robot.config.feet.end(), ee.name) > 0;
      std::printf("  %-16s link %-24s at (%.3f, %.3f, %.3f)%s  mirror %s\n", ee.name.c_str(), ee.link.c_str(), p.x(),
                  p.y(), p.z(), foot ? "  foot" : "", ee.mirror.c_str());
    }
  }
  if (!robot.config.termination_contacts.empty()) {
    std::printf("\ntermination contacts:");
    for (const auto& link : robot.config.termination_contacts) std::printf(" %s", link.c_str());
    std::printf("\n");
  }
  std::vector<std::string> problems = robot::MirrorProblems(robot);
  for (const auto& p : problems) core::LogWarning(p);
  if (options.validate && !problems.empty()) {
    throw core::FormatError(options.path + ": " + problems.front(), "fix the mirror map in the robot yaml");
  }
  if (options.validate) std::printf("\nvalid\n");
}

// --validate of an artifact: the robot its meta names (shipped, or --robot) has the artifact's
// joints, name for name (motion, dataset) or in count (trajectories' states). A robot that is not
// shipped and not given is a warning: the file may be sound, its joints are just not checked.
void CheckArtifactRobot(const formats::Artifact& artifact, const Options& options) {
  const auto& meta = artifact.meta();
  if (!meta.contains("robot")) return;
  const std::string name = meta["robot"].is_string() ? meta["robot"].get<std::string>() : meta["robot"].dump();
  std::string path = options.robot.empty() ? robot::ShippedRobotPath(name) : options.robot;
  if (options.robot.empty() && !core::FileExists(path)) {
    // Another user's robot: the file may be sound; say what was not checked.
    core::LogWarning("meta robot '", name, "' is no shipped robot: its joints are not checked (pass its yaml with --robot)");
    return;
  }
  robot::Robot robot = robot::LoadRobot(path, options.package_paths, false);
  if (robot.config.name != name) {
    throw core::FormatError(options.path + ": meta robot is '" + name + "', " + path + " is robot '" + robot.config.name + "'");
  }
  std::vector<std::string> joints;
  for (int i = 0; i < robot.model.nq(); ++i) joints.push_back(robot.model.actuated_joint(i).name);
  if (meta.contains("joint_names") && meta["joint_names"] != nlohmann::json(joints)) {
    throw core::FormatError(options.path + ": meta joint_names " + meta["joint_names"].dump().substr(0, 200) + " are not robot '" +
                                name + "''s actuated joints " + nlohmann::json(joints).dump().substr(0, 200),
                            "an artifact is read against its robot's joints in this order");
  }
  for (const auto& segment : meta.value("state_layout", nlohmann::json::array())) {
    if (segment.value("name", std::string()) == "q" && segment.value("size", -1) != robot.model.nq()) {
      throw core::FormatError(options.path + ": states hold " + std::to_string(segment.value("size", -1)) + " joints, robot '" +
                              name + "' has " + std::to_string(robot.model.nq()));
    }
  }
}

void InspectNpz(const Options& options) {
  formats::Artifact artifact = formats::ReadNpz(options.path);
  const auto& meta = artifact.meta();
  if (meta.empty()) {
    std::printf("%s: plain .npz (no meta.json)\n", options.path.c_str());
  } else {
    std::printf("%s: %s artifact, format_version %d\n", options.path.c_str(), artifact.format().c_str(),
                artifact.format_version());
    nlohmann::json header = meta;
    header.erase("fields");
    if (artifact.format() == "dataset") {
      header.erase("labels");
      header.erase("clips");
    }
    std::printf("%s\n", header.dump(2).c_str());
  }
  if (artifact.format() == "dataset" && meta.contains("labels") && meta["labels"].is_array()) {
    std::printf("\n%-3s %-24s %5s %10s  %s\n", "#", "skill", "clips", "duration", "caption");
    int index = 0;
    for (const auto& label : meta["labels"]) {
      std::string caption = label.contains("captions") && !label["captions"].empty() ? label["captions"][0].get<std::string>() : "";
      std::printf("%-3d %-24s %5d %9.2fs  %s\n", index++, label.value("name", std::string("?")).c_str(),
                  label.value("clips", 0), label.value("duration_s", 0.0), caption.c_str());
    }
  }
  std::printf("\n%-16s %-8s %-16s %12s %12s %12s\n", "array", "dtype", "shape", "min", "max", "mean");
  for (const auto& [name, array] : artifact.arrays()) {
    std::vector<double> v = array.AsDoubles();
    if (v.empty()) {
      std::printf("%-16s %-8s %-16s\n", name.c_str(), formats::DTypeName(array.dtype), array.ShapeString().c_str());
      continue;
    }
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    std::printf("%-16s %-8s %-16s %12.5g %12.5g %12.5g\n", name.c_str(), formats::DTypeName(array.dtype),
                array.ShapeString().c_str(), *lo, *hi, mean);
  }
  if (!options.validate) return;
  if (meta.empty()) {
    throw core::FormatError(options.path + ": no meta.json member, not a csi artifact",
                            "csi artifacts are written by csi tools");
  }
  formats::ReadArtifact(options.path);  // version and field-table checks, throws the first problem
  CheckArtifactRobot(artifact, options);
  for (const auto& [name, array] : artifact.arrays()) {
    for (double x : array.AsDoubles()) {
      if (!std::isfinite(x)) throw core::FormatError(options.path + ": array '" + name + "' holds NaN or inf");
    }
  }
  std::printf("\nvalid\n");
}

// The skeleton family, units and axes a mocap file's own data show (through the most specific
// shipped map that fits); the options' values, where given, win.
mocap::ImportOptions DescribeSourceFrame(const Options& options, const mocap::Clip& file_clip) {
  mocap::ImportOptions import;
  import.units_m = options.units_m;
  import.up_axis = options.up_axis;
  import.forward_axis = options.forward_axis;
  motion::SkeletonMap map;
  std::vector<std::string> families = motion::FittingFamilies(file_clip.skeleton);
  // The chains map inference finds (what `--map infer`, and `--map auto` without a fitting
  // family, would map), or why it finds none.
  // A quadruped's test (four feet level, a level spine) refuses humans; a human's alone would
  // take some dogs' poses for upright.
  auto name = [&](const motion::FoundJoint& f) { return f.joint < 0 ? std::string("-") : file_clip.skeleton.joints[f.joint].name; };
  try {
    const motion::QuadrupedChains chains = motion::FindQuadrupedChains(file_clip, options.path);
    std::printf("chains found (map inference, quadruped): pelvis %s, chest %s, neck %s, head %s, up %s\n", name(chains.pelvis).c_str(),
                name(chains.chest).c_str(), name(chains.neck).c_str(), name(chains.head).c_str(), chains.up_axis.c_str());
    for (int side = 0; side < 2; ++side) {
      std::printf("  %s hind leg %s > %s; fore leg %s > %s\n", side == 0 ? "left " : "right", name(chains.hind_hip[side]).c_str(),
                  name(chains.hind_toe[side]).c_str(), name(chains.fore_hip[side]).c_str(), name(chains.fore_toe[side]).c_str());
    }
  } catch (const core::FormatError& quadruped) {
    try {
      const motion::HumanChains chains = motion::FindHumanChains(file_clip, options.path);
      std::printf("chains found (map inference, human): pelvis %s, chest %s, head %s, up %s\n", name(chains.pelvis).c_str(),
                  name(chains.chest).c_str(), name(chains.head).c_str(), chains.up_axis.c_str());
      for (int side = 0; side < 2; ++side) {
        std::printf("  %s leg %s > %s > %s > %s > %s; arm %s > %s > %s\n", side == 0 ? "left " : "right", name(chains.hip[side]).c_str(),
                    name(chains.knee[side]).c_str(), name(chains.ankle[side]).c_str(), name(chains.toe[side]).c_str(),
                    name(chains.toe_end[side]).c_str(), name(chains.shoulder[side]).c_str(), name(chains.elbow[side]).c_str(),
                    name(chains.hand[side]).c_str());
      }
    } catch (const core::FormatError& human) {
      std::printf("chains found (map inference): none: as a human, %s; as a quadruped, %s\n", human.what(), quadruped.what());
    }
  }
  if (!motion::AnyFittingMap(file_clip.skeleton, &map)) {
    std::printf("skeleton family: none of the shipped maps fits (see csi-retarget --map auto for the joints each lacks)\n");
  } else {
    std::string all;
    for (const auto& f : families) all += (all.empty() ? "" : ", ") + f;
    std::printf("skeleton family: %s (shipped maps fit: %s)\n", map.family.c_str(), all.c_str());
    motion::SourceFrame frame = motion::DetectSourceFrame(file_clip, map);
    std::printf("units: %s, %g m per unit (a leg of %.4g units)\n", frame.units_name.c_str(), frame.units_m,
                frame.leg_length);
    std::printf("axes: up %s, forward %s (read from %s)\n", frame.up_axis.c_str(), frame.forward_axis.c_str(),
                frame.forward_from.c_str());
    if (import.units_m <= 0) import.units_m = frame.units_m;
    if (import.up_axis.empty()) import.up_axis = frame.up_axis;
    if (import.forward_axis.empty()) import.forward_axis = frame.forward_axis;
  }
  if (import.up_axis.empty()) import.up_axis = "+y";
  if (import.forward_axis.empty()) import.forward_axis = import.up_axis[1] == 'z' ? "+x" : "+z";
  return import;
}

void InspectMocap(const Options& options) {
  mocap::ImportOptions read;
  read.asf_path = options.asf;
  mocap::Clip clip = mocap::ReadMocapFile(options.path, read);
  std::printf("%s: %d joints, %d frames at %.3f fps (%.2f s)\n", options.path.c_str(), clip.skeleton.size(),
              clip.num_frames, clip.fps, clip.duration_s());
  mocap::ImportOptions import = DescribeSourceFrame(options, clip);
  mocap::ConvertToWorld(import.units_m, import.up_axis, import.forward_axis, &clip);
  std::vector<Eigen::Isometry3d> rest, first;
  mocap::RestPose(clip.skeleton, &rest);
  mocap::GlobalPose(clip, 0, &first);
  std::printf("\n%-28s %-20s %26s %26s\n", "joint", "parent", "rest position (m)", "frame 0 position (m)");
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY), upper = -lower;
  for (int j = 0; j < clip.skeleton.size(); ++j) {
    const auto& joint = clip.skeleton.joints[j];
    Eigen::Vector3d r = rest[j].translation(), p = first[j].translation();
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
    std::printf("%-28s %-20s (%7.3f, %7.3f, %7.3f)  (%7.3f, %7.3f, %7.3f)\n", joint.name.c_str(),
                joint.parent >= 0 ? clip.skeleton.joints[joint.parent].name.c_str() : "-", r.x(), r.y(), r.z(), p.x(),
                p.y(), p.z());
  }
  std::printf("\nframe 0 extent  x %.3f  y %.3f  z %.3f m (Z up after up axis %s, %g m per unit)\n",
              upper.x() - lower.x(), upper.y() - lower.y(), upper.z() - lower.z(), import.up_axis.c_str(),
              import.units_m);
}

// An ONNX file: its interface, opset and producer, then the deploy config it carries (csi-export
// embeds policy.yaml as metadata `csi_deploy_config`), or the one beside it.
void InspectOnnx(const Options& options) {
  const deploy::OnnxSummary s = deploy::ReadOnnxSummary(options.path);
  std::printf("onnx model  %s\n", options.path.c_str());
  std::printf("  ir_version %lld, opset %lld, producer %s %s, graph %s: %lld nodes, %lld parameters\n",
              static_cast<long long>(s.ir_version), static_cast<long long>(s.opset), s.producer.c_str(),
              s.producer_version.c_str(), s.graph_name.c_str(), static_cast<long long>(s.nodes),
              static_cast<long long>(s.parameters));
  auto print_values = [](const char* what, const std::vector<deploy::OnnxValueInfo>& values) {
    for (const auto& v : values) {
      std::string shape;
      for (const auto& d : v.shape) shape += (shape.empty() ? "" : ", ") + d;
      std::printf("  %-7s %-14s %s [%s]\n", what, v.name.c_str(), v.type.c_str(), shape.c_str());
    }
  };
  print_values("input", s.inputs);
  print_values("output", s.outputs);
  std::string config;
  for (const auto& [key, value] : s.metadata) {
    if (key == "csi_deploy_config") config = value;
    else std::printf("  metadata %s: %s\n", key.c_str(), value.c_str());
  }
  const std::string beside = fs::path(options.path).replace_extension(".yaml").string();
  if (config.empty() && fs::exists(beside)) config = core::ReadFile(beside);
  if (config.empty()) {
    std::printf("no deploy config (not a csi-export file, and no %s beside it)\n", beside.c_str());
    return;
  }
  std::printf("deploy config:\n%s", config.c_str());
}

// A checkpoint through its JSON sidecar (no libtorch needed): what it was trained as, how far,
// and what a rollout of it needs; --validate makes the readers' check (exit 4 naming the key).
void InspectCheckpoint(const Options& options) {
  const std::string& path = options.path;
  const bool sidecar_given = path.size() > 8 && path.compare(path.size() - 8, 8, ".pt.json") == 0;
  const std::string sidecar = sidecar_given ? path : path + ".json";
  const std::string archive = sidecar_given ? path.substr(0, path.size() - 5) : path;
  if (!core::FileExists(sidecar)) {
    throw core::InputError("no checkpoint sidecar '" + sidecar + "'", "csi-train writes it beside the .pt; copy both");
  }
  const nlohmann::json header = core::ParseJson(core::ReadFile(sidecar), sidecar);
  std::string problem;
  try {
    formats::ValidateCheckpointHeader(header, sidecar);
  } catch (const core::FormatError& e) {
    if (options.validate) throw;
    problem = e.what();
  }
  if (!problem.empty()) {
    core::LogWarning(problem);
    std::printf("%s\n", header.dump(2).c_str());
    return;
  }
  std::printf("%s: checkpoint, format_version %d\n", archive.c_str(), header["format_version"].get<int>());
  std::printf("method %s  robot %s  iteration %lld  env steps %lld\n", header["method"].get<std::string>().c_str(),
              header["robot"].get<std::string>().c_str(), static_cast<long long>(header["iteration"].get<int64_t>()),
              static_cast<long long>(header["env_steps"].get<int64_t>()));
  std::printf("dataset %s\n", header["dataset"].get<std::string>().c_str());
  std::printf("observation %lld  action %lld  discriminator windows of %d states%s\n",
              static_cast<long long>(header["observation_size"].get<int64_t>()),
              static_cast<long long>(header["action_size"].get<int64_t>()), header.value("discriminator_states", 2),
              header.value("blind_policy", false) ? "  blind policy" : "");
  if (header.contains("env")) {
    const nlohmann::json& env = header["env"];
    const double dt = env.value("physics_dt", 0.0) * env.value("physics_steps_per_control", 0);
    if (dt > 0) std::printf("control %.1f Hz  action scale %g\n", 1.0 / dt, env.value("action_scale", 1.0));
  }
  std::printf("\n%-3s %s\n", "#", "skill");
  int index = 0;
  for (const auto& name : header["label_names"]) std::printf("%-3d %s\n", index++, name.get<std::string>().c_str());
  if (!options.validate) return;
  if (!core::FileExists(archive)) {
    throw core::InputError("no checkpoint archive '" + archive + "' beside its sidecar", "copy the .pt with its .pt.json");
  }
  if (options.verify_checkpoint) options.verify_checkpoint(archive);
  std::printf("\nvalid\n");
}

}  // namespace

void Options::Register(CLI::App& app) {
  app.add_option("path", path, "ROBOT.urdf, ROBOT.yaml, FILE.npz, POLICY.onnx or a mocap file")->required();
  core::AddPackagePathOption(app, &package_paths);
  app.add_flag("--validate", validate, "exit 4 when the file has any problem");
  app.add_flag("--skip_meshes", skip_meshes, "do not load mesh files");
  app.add_option("--robot", robot, "--validate of an artifact: the yaml of the robot its meta names (default data/robots/NAME/NAME.yaml)");
  app.add_option("--units_m", units_m, "mocap: metres per file unit (0: found from the data)");
  app.add_option("--up_axis", up_axis, "mocap: the file's up axis (+x -x +y -y +z -z; default: found from the data)");
  app.add_option("--forward_axis", forward_axis,
                 "mocap: the subject's facing axis in the file's rest pose (default: found from the data)");
  app.add_option("--asf", asf, "mocap: the ASF skeleton of an AMC file (default SUBJECT.asf beside it)");
}

void Options::Check() const {
  if (path.empty()) throw core::UsageError("no file given", "csi-inspect FILE.npz | ROBOT.urdf | ROBOT.yaml");
}

void Run(const Options& options) {
  options.Check();
  std::string ext = fs::path(options.path).extension().string();
  if (ext == ".npz") {
    InspectNpz(options);
  } else if (ext == ".urdf" || ext == ".yaml" || ext == ".yml") {
    InspectRobot(options);
  } else if (ext == ".pt" || (ext == ".json" && fs::path(options.path).stem().extension() == ".pt")) {
    InspectCheckpoint(options);
  } else if (ext == ".onnx") {
    InspectOnnx(options);
  } else if (ext == ".bvh" || ext == ".fbx" || ext == ".amc" || ext == ".txt") {
    InspectMocap(options);
  } else {
    throw core::UsageError("cannot inspect '" + options.path + "': unknown extension '" + ext + "'",
                           "csi-inspect reads .npz artifacts, .urdf robots, robot .yaml files, .onnx policies, .pt checkpoints (with their .pt.json) and .bvh/.fbx/.amc mocap");
  }
}

}  // namespace csi::inspect
