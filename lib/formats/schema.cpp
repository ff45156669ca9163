#include "formats/schema.h"

namespace csi::formats {
namespace {

// Per-frame robot state shared by `motion` (one clip) and `dataset` (clips concatenated along F).
std::vector<FieldSpec> FrameFields(const std::string& frames) {
  return {
      {"root_pos", DType::kFloat64, {frames, "3"}, "root link origin in the world frame, m (Z up)"},
      {"root_quat", DType::kFloat64, {frames, "4"}, "world_from_root rotation as a unit quaternion x, y, z, w"},
      {"joint_pos", DType::kFloat64, {frames, "nq"}, "actuated joint positions, rad or m, robot yaml order"},
      {"joint_vel", DType::kFloat64, {frames, "nq"}, "actuated joint velocities, rad/s or m/s"},
      {"root_lin_vel", DType::kFloat64, {frames, "3"}, "root linear velocity in the world frame, m/s"},
      {"root_ang_vel", DType::kFloat64, {frames, "3"}, "root angular velocity in the world frame, rad/s"},
      {"ee_pos", DType::kFloat64, {frames, "ne", "3"}, "end-effector positions in the world frame, m"},
      {"foot_contact", DType::kBool, {frames, "nf"}, "foot in contact with the ground"},
  };
}

std::vector<FormatSchema> MakeFormats() {
  std::vector<FormatSchema> formats;
  const std::vector<std::string> robot_meta = {"fps", "robot", "joint_names", "ee_names", "foot_names"};
  const std::vector<MetaDim> robot_dims = {{"nq", "joint_names"}, {"ne", "ee_names"}, {"nf", "foot_names"}};

  FormatSchema motion{"motion", 1, "one clip in robot states at a fixed fps (csi-retarget)", FrameFields("T"),
                      robot_meta, robot_dims};
  for (const char* key : {"source", "map", "quality"}) motion.required_meta.push_back(key);
  formats.push_back(motion);

  FormatSchema dataset{"dataset", 1, "labelled reference clips, concatenated along F (csi-label)", FrameFields("F"),
                       robot_meta, robot_dims};
  dataset.fields.push_back({"clip_start", DType::kInt64, {"C"}, "first frame of each clip in the F axis"});
  dataset.fields.push_back({"clip_length", DType::kInt64, {"C"}, "frames of each clip"});
  dataset.fields.push_back({"clip_label", DType::kInt32, {"C"}, "label index of each clip into meta labels"});
  dataset.fields.push_back({"clip_loop", DType::kBool, {"C"}, "clip may be played cyclically"});
  for (const char* key : {"labels", "clips"}) dataset.required_meta.push_back(key);
  formats.push_back(dataset);

  FormatSchema trajectories{"trajectories", 1, "policy rollouts in discriminator states (csi-rollout)", {}, {}, {}};
  trajectories.fields = {
      {"states", DType::kFloat32, {"N", "T", "ds"}, "discriminator state s_t per trajectory and step"},
      {"labels", DType::kInt32, {"N", "T"}, "commanded label index per step"},
      {"terminated", DType::kBool, {"N", "T"}, "episode terminated at this step (fell)"},
      {"seeds", DType::kUInt64, {"N"}, "environment seed of each trajectory"},
  };
  trajectories.required_meta = {"robot", "fps", "state_layout", "label_names"};
  formats.push_back(trajectories);
  return formats;
}

}  // namespace

const std::vector<FormatSchema>& KnownFormats() {
  static const std::vector<FormatSchema> formats = MakeFormats();
  return formats;
}

const FormatSchema* FindFormat(const std::string& name) {
  for (const auto& format : KnownFormats())
    if (format.name == name) return &format;
  return nullptr;
}

}  // namespace csi::formats
