#include "motion/spacetime_ik.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"

namespace csi::motion {
namespace {

Eigen::Vector3d LogRotation(const Eigen::Matrix3d& r) {
  Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

struct KeypointRef {
  int link;
  Eigen::Vector3d offset;
  double weight;
};

class SpacetimeIk {
 public:
  SpacetimeIk(const robot::Robot& robot, const std::vector<KeypointRef>& keypoints, const Targets& targets,
              const std::vector<SolePoint>& soles, double fps, const SpacetimeOptions& options)
      : robot_(robot), model_(robot.model), keypoints_(keypoints), targets_(targets), soles_(soles), options_(options),
        frames_(targets.num_frames()), nq_(model_.nq()), nv_(6 + nq_), fps_(fps), default_q_(robot.DefaultPose()) {
    const int n = frames_ * nv_;
    // Upper-triangular CSC pattern (what CHOLMOD factorises without a transpose): column c of
    // frame t holds the rows from the start of frame t - 2 down to the diagonal.
    hessian_.resize(n, n);
    std::vector<int> outer(n + 1, 0);
    for (int c = 0; c < n; ++c) outer[c + 1] = outer[c] + (c - FirstRow(c) + 1);
    hessian_.resizeNonZeros(outer[n]);
    std::copy(outer.begin(), outer.end(), hessian_.outerIndexPtr());
    for (int c = 0; c < n; ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k) hessian_.innerIndexPtr()[k] = FirstRow(c) + (k - outer[c]);
    std::fill(hessian_.valuePtr(), hessian_.valuePtr() + outer[n], 1.0);
    // Simplicial: the supernodal factorisation's OpenMP/BLAS threading costs more than it
    // saves on a band this narrow (measured: 139 vs 278 frames/s for H1 on this machine).
    // The matrix is already banded in frame order: any fill-reducing permutation only adds work.
    solver_.cholmod().nmethods = 1;
    solver_.cholmod().method[0].ordering = CHOLMOD_NATURAL;
    solver_.cholmod().postorder = 0;
    solver_.analyzePattern(hessian_);
    blocks_.assign(static_cast<size_t>(frames_) * 3, Eigen::MatrixXd::Zero(nv_, nv_));
    gradient_.resize(n);
  }

  void set_contacts(const std::vector<std::vector<bool>>* contacts) { contacts_ = contacts; }
  void Initialize(RobotMotion& motion, int iterations) const { InitializePerFrame(motion, iterations); }

  void Solve(RobotMotion& motion, int iterations) {
    double lambda = 1e-3;
    double cost = Linearize(motion);
    for (int it = 0; it < iterations; ++it) {
      core::ThrowIfInterrupted();
      bool accepted = false;
      for (int attempt = 0; attempt < 6 && !accepted; ++attempt) {
        Eigen::VectorXd step = SolveStep(lambda);
        RobotMotion trial = Apply(motion, step);
        // Linearise the trial into fresh buffers; the current ones come back if it is rejected.
        std::swap(blocks_, spare_blocks_);
        std::swap(gradient_, spare_gradient_);
        if (blocks_.size() != spare_blocks_.size()) {
          blocks_.assign(spare_blocks_.size(), Eigen::MatrixXd::Zero(nv_, nv_));
          gradient_.resize(spare_gradient_.size());
        }
        double trial_cost = Linearize(trial);
        core::LogDebug("LM iteration ", it, " lambda ", lambda, " cost ", cost, " -> ", trial_cost);
        if (trial_cost < cost) {
          double relative = (cost - trial_cost) / std::max(cost, 1e-12);
          motion = std::move(trial);
          cost = trial_cost;
          lambda = std::max(lambda / 3, 1e-7);
          accepted = true;
          if (relative < 1e-3) return;
        } else {
          std::swap(blocks_, spare_blocks_);
          std::swap(gradient_, spare_gradient_);
          lambda *= 5;
        }
      }
      if (!accepted) return;  // at a minimum within numerical precision
    }
  }

 private:
  Eigen::MatrixXd& Block(int t, int k) { return blocks_[static_cast<size_t>(t) * 3 + k]; }
  int FirstRow(int column) const { return std::max(0, (column / nv_ - 2) * nv_); }

  // Residuals that touch frame t alone (keypoints, root, posture, limits, ground, contact
  // height): adds J^T J to h and J^T r to g, returns their cost. `data` holds the frame's FK.
  double LocalTerms(int t, const Eigen::Isometry3d& root, const Eigen::VectorXd& q, const robot::RobotData& data,
                    Eigen::Ref<Eigen::MatrixXd> h, Eigen::Ref<Eigen::VectorXd> g) const {
    double cost = 0.0;
    // All keypoint rows stacked, so J^T J is one product instead of one per keypoint.
    const int rows = 3 * static_cast<int>(keypoints_.size());
    Eigen::MatrixXd j(rows, nv_);
    Eigen::VectorXd r(rows);
    for (size_t k = 0; k < keypoints_.size(); ++k) {
      const KeypointRef& kp = keypoints_[k];
      double w = options_.keypoint * kp.weight;
      Eigen::Vector3d p = data.world_from_link[kp.link] * kp.offset;
      r.segment<3>(3 * k) = w * (p - targets_.keypoints[t][k]);
      j.middleRows<3>(3 * k) = w * robot::FrameJacobian(model_, data, kp.link, kp.offset).topRows(3);
    }
    h.selfadjointView<Eigen::Upper>().rankUpdate(j.transpose());
    h.triangularView<Eigen::StrictlyLower>() = h.transpose();
    g.noalias() += j.transpose() * r;
    cost += r.squaredNorm();
    {
      double w = options_.root_rotation;
      Eigen::Vector3d r = w * LogRotation(root.linear() * targets_.root[t].linear().transpose());
      h.block<3, 3>(3, 3).diagonal().array() += w * w;
      g.segment<3>(3) += w * r;
      cost += r.squaredNorm();
      w = options_.root_position;
      Eigen::Vector3d rp = w * (root.translation() - targets_.root[t].translation());
      h.block<3, 3>(0, 0).diagonal().array() += w * w;
      g.segment<3>(0) += w * rp;
      cost += rp.squaredNorm();
    }
    for (int i = 0; i < nq_; ++i) {
      double w = options_.posture;
      double r = w * (q[i] - default_q_[i]);
      const auto& limits = model_.actuated_joint(i).limits;
      double wl = options_.joint_limit, rl = 0.0;
      if (limits.has_position_limits && q[i] > limits.upper) rl = wl * (q[i] - limits.upper);
      if (limits.has_position_limits && q[i] < limits.lower) rl = wl * (q[i] - limits.lower);
      int c = 6 + i;
      h(c, c) += w * w + (rl != 0.0 ? wl * wl : 0.0);
      g[c] += w * r + wl * rl;
      cost += r * r + rl * rl;
    }
    for (const SolePoint& sole : soles_) {
      Eigen::Vector3d p = data.world_from_link[sole.link] * sole.point_in_link;
      double height = p.z() - sole.radius;
      bool in_contact = contacts_ && (*contacts_)[t][sole.foot];
      double w = in_contact ? options_.contact : (height < 0 ? options_.ground : 0.0);
      if (w == 0.0) continue;
      if (height < 0 && in_contact) w = std::max(w, options_.ground);
      Eigen::MatrixXd j = w * robot::FrameJacobian(model_, data, sole.link, sole.point_in_link).row(2);
      Eigen::VectorXd r(1);
      r[0] = w * height;
      h.noalias() += j.transpose() * j;
      g.noalias() += j.transpose() * r;
      cost += r.squaredNorm();
    }
    return cost;
  }

  // A start for the spacetime problem: each frame solved alone by damped Gauss-Newton, warm
  // started from the previous frame (a few dense nv x nv solves per frame).
  void InitializePerFrame(RobotMotion& motion, int iterations) const {
    robot::RobotData data(model_);
    Eigen::MatrixXd h(nv_, nv_);
    Eigen::VectorXd g(nv_);
    for (int t = 0; t < frames_; ++t) {
      if (t > 0) motion.q[t] = motion.q[t - 1];
      for (int it = 0; it < iterations; ++it) {
        robot::ForwardKinematics(model_, data, motion.world_from_root[t], motion.q[t]);
        h.setZero();
        g.setZero();
        LocalTerms(t, motion.world_from_root[t], motion.q[t], data, h, g);
        h.diagonal().array() += 1e-3 * h.diagonal().array() + 1e-6;
        Eigen::VectorXd d = -h.ldlt().solve(g);
        if (!d.allFinite()) break;
        ApplyFrame(motion, t, d);
      }
    }
  }

  // Residuals of the whole clip at `motion`: fills blocks_ and gradient_, returns the cost.
  double Linearize(const RobotMotion& motion) {
    for (auto& b : blocks_) b.setZero();
    gradient_.setZero();
    double cost = 0.0;
    robot::RobotData data(model_);
    const double accel_scale = options_.acceleration * (fps_ / 30.0) * (fps_ / 30.0);
    std::vector<Eigen::MatrixXd> foot_jacobians(robot_.config.feet.size());
    std::vector<Eigen::Vector3d> foot_positions(robot_.config.feet.size());
    std::vector<Eigen::MatrixXd> previous_foot_jacobians;
    std::vector<Eigen::Vector3d> previous_foot_positions;
    for (int t = 0; t < frames_; ++t) {
      const Eigen::Isometry3d& root = motion.world_from_root[t];
      const Eigen::VectorXd& q = motion.q[t];
      robot::ForwardKinematics(model_, data, root, q);
      cost += LocalTerms(t, root, q, data, Block(t, 0), gradient_.segment(static_cast<Eigen::Index>(t) * nv_, nv_));
      if (contacts_) {
        for (size_t f = 0; f < robot_.config.feet.size(); ++f) {
          const auto& ee = robot_.config.end_effectors[robot_.EndEffectorIndex(robot_.config.feet[f])];
          int link = model_.FindLink(ee.link);
          foot_positions[f] = data.world_from_link[link] * ee.offset_in_link;
          foot_jacobians[f] = robot::FrameJacobian(model_, data, link, ee.offset_in_link).topRows(2);
          if (t > 0 && (*contacts_)[t][f] && (*contacts_)[t - 1][f]) {
            double w = options_.contact;
            Eigen::Vector2d r = w * (foot_positions[f] - previous_foot_positions[f]).head<2>();
            Eigen::MatrixXd jb = w * foot_jacobians[f], ja = -w * previous_foot_jacobians[f];
            Block(t - 1, 0).noalias() += ja.transpose() * ja;
            Block(t, 0).noalias() += jb.transpose() * jb;
            Block(t - 1, 1).noalias() += ja.transpose() * jb;
            gradient_.segment(static_cast<Eigen::Index>(t - 1) * nv_, nv_).noalias() += ja.transpose() * r;
            gradient_.segment(static_cast<Eigen::Index>(t) * nv_, nv_).noalias() += jb.transpose() * r;
            cost += r.squaredNorm();
          }
        }
        previous_foot_jacobians = foot_jacobians;
        previous_foot_positions = foot_positions;
      }
      // Second differences over frames t-2, t-1, t with coefficients (1, -2, 1).
      if (t >= 2 && accel_scale > 0) {
        const double w = std::sqrt(accel_scale);
        Eigen::VectorXd r(nv_);
        const Eigen::Isometry3d& a = motion.world_from_root[t - 2];
        const Eigen::Isometry3d& b = motion.world_from_root[t - 1];
        r.head<3>() = root.translation() - 2 * b.translation() + a.translation();
        r.segment<3>(3) = LogRotation(root.linear() * b.linear().transpose()) - LogRotation(b.linear() * a.linear().transpose());
        r.tail(nq_) = q - 2 * motion.q[t - 1] + motion.q[t - 2];
        r *= w;
        const double c[3] = {1.0, -2.0, 1.0};
        for (int x = 0; x < 3; ++x) {
          gradient_.segment(static_cast<Eigen::Index>(t - 2 + x) * nv_, nv_) += w * c[x] * r;
          for (int y = x; y < 3; ++y) Block(t - 2 + x, y - x).diagonal().array() += w * w * c[x] * c[y];
        }
        cost += r.squaredNorm();
      }
    }
    return cost;
  }

  Eigen::VectorXd SolveStep(double lambda) {
    double* values = hessian_.valuePtr();
    const int* outer = hessian_.outerIndexPtr();
    const int n = frames_ * nv_;
    for (int c = 0; c < n; ++c) {
      const int t = c / nv_, i = c % nv_;
      // Upper entries of column c, frame by frame: H(frame s, frame t) = block (s, t - s), whose
      // column i (contiguous, column-major) holds the rows of frame s.
      double* out = values + outer[c];
      for (int s = FirstRow(c) / nv_; s <= t; ++s) {
        const Eigen::MatrixXd& block = blocks_[static_cast<size_t>(s) * 3 + (t - s)];
        const int count = s == t ? i + 1 : nv_;
        std::copy(block.col(i).data(), block.col(i).data() + count, out);
        out += count;
      }
      values[outer[c + 1] - 1] += lambda * values[outer[c + 1] - 1] + 1e-9;  // LM damping on the diagonal
    }
    solver_.factorize(hessian_);
    if (solver_.info() != Eigen::Success) {
      throw core::NumericalError("CHOLMOD could not factorise the retargeting normal equations",
                                 "check the map's weights; the problem may be degenerate");
    }
    Eigen::VectorXd step = solver_.solve(-gradient_);
    if (!step.allFinite()) throw core::NumericalError("retargeting step is not finite");
    return step;
  }

  // x <- x (+) d for one frame: root translation added, root rotation turned by exp(w) in the
  // world frame (the Jacobian's convention), joints added.
  void ApplyFrame(RobotMotion& motion, int t, const Eigen::Ref<const Eigen::VectorXd>& d) const {
    motion.world_from_root[t].translation() += d.head<3>();
    Eigen::Vector3d w = d.segment<3>(3);
    if (w.norm() > 1e-12) {
      motion.world_from_root[t].linear() =
          Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * motion.world_from_root[t].linear();
    }
    motion.q[t] += d.tail(nq_);
  }

  RobotMotion Apply(const RobotMotion& motion, const Eigen::VectorXd& step) const {
    RobotMotion out = motion;
    for (int t = 0; t < frames_; ++t) ApplyFrame(out, t, step.segment(static_cast<Eigen::Index>(t) * nv_, nv_));
    return out;
  }

  const robot::Robot& robot_;
  const robot::RobotModel& model_;
  std::vector<KeypointRef> keypoints_;
  const Targets& targets_;
  const std::vector<SolePoint>& soles_;
  SpacetimeOptions options_;
  const int frames_, nq_, nv_;
  const double fps_;
  const Eigen::VectorXd default_q_;
  const std::vector<std::vector<bool>>* contacts_ = nullptr;
  std::vector<Eigen::MatrixXd> blocks_;  // (t, t + k) for k = 0, 1, 2, row-major over t
  Eigen::VectorXd gradient_;
  std::vector<Eigen::MatrixXd> spare_blocks_;
  Eigen::VectorXd spare_gradient_;
  Eigen::SparseMatrix<double> hessian_;
  Eigen::CholmodSimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Upper> solver_;
};

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<size_t>(fraction * values.size()))];
}

}  // namespace

std::string ContactThresholdProblem(const SpacetimeOptions& options) {
  if (!(options.contact_height > 0 && options.contact_height < 1)) {
    return "contact_height " + std::to_string(options.contact_height) + " m is outside (0, 1)";
  }
  if (!(options.contact_speed > 0 && options.contact_speed < 10)) {
    return "contact_speed " + std::to_string(options.contact_speed) + " m/s is outside (0, 10)";
  }
  return "";
}

RobotMotion SolveSpacetimeIk(const robot::Robot& robot, const SkeletonMap& map, Targets targets, double fps,
                             const SpacetimeOptions& options, Quality* quality) {
  if (!robot.model.floating_base()) {
    throw core::FormatError("spacetime retargeting needs a floating-base robot; '" + robot.config.name + "' is fixed");
  }
  if (robot.config.feet.empty()) {  // the ground and the contacts are found through the feet
    throw core::FormatError("spacetime retargeting needs the robot's feet; '" + robot.config.name + "' lists none",
                            "give the robot yaml feet: [the end-effectors it stands on]");
  }
  std::vector<KeypointRef> keypoints;
  for (const auto& k : map.keypoints) keypoints.push_back({robot.model.FindLink(k.link), k.offset_in_link, k.weight});
  std::vector<SolePoint> soles = FootSolePoints(robot);
  RobotMotion motion;
  motion.fps = fps;
  for (int t = 0; t < targets.num_frames(); ++t) {
    motion.world_from_root.push_back(targets.root[t]);
    motion.q.push_back(robot.DefaultPose());
  }
  // The free pass only has to find the ground and the contacts: half the iterations do.
  // Frames solved alone are close enough to find the ground and the contacts; the spacetime
  // problem then runs once, with them (a free spacetime pass first changed little and cost a
  // third of the time).
  SpacetimeIk ik(robot, keypoints, targets, soles, fps, options);
  ik.Initialize(motion, 8);

  // The robot's feet define the ground: shift everything so the lower part of each foot's
  // trajectory (its stance) sits at z = 0, then solve again holding contacts.
  auto heights = SoleHeights(robot, motion, soles);
  double shift = INFINITY;
  for (size_t f = 0; f < robot.config.feet.size(); ++f) {
    std::vector<double> foot;
    for (const auto& frame : heights) foot.push_back(frame[f]);
    shift = std::min(shift, Percentile(foot, 0.1));
  }
  if (std::isfinite(shift)) {
    for (int t = 0; t < targets.num_frames(); ++t) {
      motion.world_from_root[t].translation().z() -= shift;
      targets.root[t].translation().z() -= shift;
      for (auto& k : targets.keypoints[t]) k.z() -= shift;
    }
  }
  auto contacts = FootContacts(robot, motion, soles, options.contact_height, options.contact_speed);
  SpacetimeIk refine(robot, keypoints, targets, soles, fps, options);
  refine.set_contacts(&contacts);
  refine.Solve(motion, options.iterations);

  for (auto& q : motion.q) {
    for (int i = 0; i < robot.model.nq(); ++i) {
      const auto& limits = robot.model.actuated_joint(i).limits;
      if (limits.has_position_limits) q[i] = std::clamp(q[i], limits.lower, limits.upper);
    }
  }
  LiftAboveGround(robot, soles, &motion);  // removes the last millimetres the penalty left
  robot::RobotData data(robot.model);
  double error_sum = 0.0, error_max = 0.0;
  int worst_frame = 0, worst_keypoint = 0;
  std::vector<double> per_keypoint(keypoints.size(), 0.0);
  for (int t = 0; t < motion.num_frames(); ++t) {
    if (!motion.q[t].allFinite() || !motion.world_from_root[t].matrix().allFinite()) {
      throw core::NumericalError("retargeting produced a non-finite pose at frame " + std::to_string(t));
    }
    robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
    for (size_t k = 0; k < keypoints.size(); ++k) {
      double e = (data.world_from_link[keypoints[k].link] * keypoints[k].offset - targets.keypoints[t][k]).norm();
      error_sum += e;
      per_keypoint[k] += e / motion.num_frames();
      if (e > error_max) {
        error_max = e;
        worst_frame = t;
        worst_keypoint = static_cast<int>(k);
      }
    }
  }
  if (!keypoints.empty()) {
    core::LogDebug("largest keypoint error ", error_max * 100, " cm at frame ", worst_frame, ": ",
                   map.keypoints[worst_keypoint].link, " <- ", map.keypoints[worst_keypoint].source);
  }
  for (size_t k = 0; k < keypoints.size(); ++k) {
    core::LogDebug("keypoint ", map.keypoints[k].link, " <- ", map.keypoints[k].source, ": mean error ",
                   per_keypoint[k] * 100, " cm");
  }
  quality->keypoint_error_mean_m = error_sum / std::max<size_t>(1, keypoints.size() * motion.num_frames());
  quality->keypoint_error_max_m = error_max;
  MeasureQuality(robot, motion, soles, quality);
  return motion;
}

}  // namespace csi::motion
