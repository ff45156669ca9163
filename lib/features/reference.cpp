#include "features/reference.h"

#include "core/error.h"

namespace csi::features {

ReferenceMotions::ReferenceMotions(const robot::Robot& robot, const formats::Artifact& a) {
  std::vector<std::string> joints = a.meta().value("joint_names", std::vector<std::string>());
  if (joints != robot.model.ActuatedJointNames() || a.meta().value("robot", std::string()) != robot.config.name) {
    throw core::FormatError(a.source() + ": reference motions are for robot '" + a.meta().value("robot", std::string()) +
                                "', the environment's is '" + robot.config.name + "'",
                            "use a dataset labelled for this robot");
  }
  fps_ = a.meta()["fps"].get<double>();
  const auto pos = a.Get("root_pos").Values<double>(), quat = a.Get("root_quat").Values<double>();
  const auto q = a.Get("joint_pos").Values<double>(), qd = a.Get("joint_vel").Values<double>();
  const auto v = a.Get("root_lin_vel").Values<double>(), w = a.Get("root_ang_vel").Values<double>();
  const auto ee = a.Get("ee_pos").Values<double>();
  const int nq = robot.model.nq(), ne = static_cast<int>(robot.config.end_effectors.size());
  const size_t frames = pos.size() / 3;
  for (size_t t = 0; t < frames; ++t) {
    KinematicState s;
    s.world_from_root.translation() = Eigen::Vector3d(pos[3 * t], pos[3 * t + 1], pos[3 * t + 2]);
    s.world_from_root.linear() =
        Eigen::Quaterniond(quat[4 * t + 3], quat[4 * t], quat[4 * t + 1], quat[4 * t + 2]).normalized().toRotationMatrix();
    s.root_lin_vel = Eigen::Vector3d(v[3 * t], v[3 * t + 1], v[3 * t + 2]);
    s.root_ang_vel = Eigen::Vector3d(w[3 * t], w[3 * t + 1], w[3 * t + 2]);
    s.q = Eigen::Map<const Eigen::VectorXd>(&q[t * nq], nq);
    s.qd = Eigen::Map<const Eigen::VectorXd>(&qd[t * nq], nq);
    for (int e = 0; e < ne; ++e) s.ee_pos.emplace_back(ee[(t * ne + e) * 3], ee[(t * ne + e) * 3 + 1], ee[(t * ne + e) * 3 + 2]);
    if (!robot.config.floating_base) {
      // A fixed-base robot cannot follow the clip's root: its references are the joint motion
      // on the mounted root (as the simulation reports it), or the discriminator would tell
      // policy from reference by the root alone (height bob, tilt, velocity of a march).
      s.world_from_root = Eigen::Isometry3d::Identity();
      s.world_from_root.translation().z() = MountHeight(robot);
      s.root_lin_vel.setZero();
      s.root_ang_vel.setZero();
      s.ee_pos = EndEffectorPositions(robot, s.world_from_root, s.q);
    }
    frames_.push_back(std::move(s));
  }
  if (a.format() == "dataset") {
    const auto starts = a.Get("clip_start").Values<int64_t>(), lengths = a.Get("clip_length").Values<int64_t>();
    const auto labels = a.Get("clip_label").Values<int32_t>();
    const auto loops = a.Get("clip_loop").Values<bool>();
    for (size_t c = 0; c < starts.size(); ++c) {
      clips_.push_back({static_cast<int>(starts[c]), static_cast<int>(lengths[c]), labels[c], bool(loops[c])});
    }
    for (const auto& label : a.meta()["labels"]) label_names_.push_back(label.value("name", std::string()));
  } else {
    clips_.push_back({0, static_cast<int>(frames), 0});
    label_names_.push_back(a.meta().value("source", std::string("motion")));
  }
}

ReferenceWindowRows BuildReferenceWindowRows(const robot::Robot& robot, const ReferenceMotions& refs, int states) {
  const int ds = DiscriminatorStateSize(robot);
  ReferenceWindowRows rows;
  rows.width = states * ds;
  std::vector<float> s(ds);
  for (size_t c = 0; c < refs.clips().size(); ++c) {
    const ReferenceClip& clip = refs.clips()[c];
    for (int f = clip.start; f + states <= clip.start + clip.length; ++f) {
      for (int k = 0; k < states; ++k) {
        DiscriminatorState(robot, refs.frames()[f + k], s.data());
        rows.data.insert(rows.data.end(), s.begin(), s.end());
      }
      rows.clip.push_back(static_cast<int>(c));
      rows.label.push_back(clip.label);
      rows.frame.push_back(f + states - 2);
    }
  }
  return rows;
}

}  // namespace csi::features
