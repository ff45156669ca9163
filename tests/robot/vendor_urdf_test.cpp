// Our robot descriptions against the vendors' own URDFs (with their package:// meshes) in
// ../shared/data/robots: same actuated joint names and axes, joint limits within 5 % of the
// vendor's range, total mass within 10 %, standing height within 5 % in our default pose.
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <cstdio>
#include <map>

#include "robot/kinematics.h"
#include "robot/robot_config.h"
#include "robot/urdf_loader.h"
#include "test_util.h"

namespace csi::robot {
namespace {

struct Pair {
  const char* ours;
  const char* vendor_urdf;
  const char* vendor_mjcf;  // consulted only where the URDF carries placeholder limits
};

// BRUCE's URDF gives every joint [-3.1415, 3.1415] and effort 1000, which are placeholders;
// its MJCF of the same release holds the working ranges.
bool IsPlaceholder(const JointLimits& limits) {
  return limits.has_position_limits && std::abs(limits.lower + 3.1415) < 1e-3 && std::abs(limits.upper - 3.1415) < 1e-3 &&
         limits.effort >= 1000;
}

std::map<std::string, std::pair<double, double>> MjcfRanges(const std::string& path) {
  std::map<std::string, std::pair<double, double>> ranges;
  TiXmlDocument doc(path.c_str());
  if (!doc.LoadFile()) return ranges;
  std::vector<TiXmlElement*> stack = {doc.RootElement()};
  while (!stack.empty()) {
    TiXmlElement* e = stack.back();
    stack.pop_back();
    if (std::string(e->Value()) == "joint" && e->Attribute("name") && e->Attribute("range")) {
      double lo, hi;
      if (std::sscanf(e->Attribute("range"), "%lf %lf", &lo, &hi) == 2) ranges[e->Attribute("name")] = {lo, hi};
    }
    for (TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
  return ranges;
}

double StandingHeight(const RobotModel& model, const Eigen::VectorXd& q) {
  RobotData data(model);
  ForwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
  Eigen::Vector3d lower, upper;
  EXPECT_TRUE(GeometryBounds(model, data, &lower, &upper)) << model.name();
  return upper.z() - lower.z();
}

void CompareWithVendor(const Pair& pair) {
  Robot ours = LoadRobot(csi::testing::SourcePath(pair.ours), {});
  UrdfOptions options;
  options.package_paths = {csi::testing::SharedData("robots")};
  options.actuated_joints = ours.model.ActuatedJointNames();  // vendor joints we do not model are locked
  RobotModel vendor = LoadUrdf(csi::testing::SharedData(pair.vendor_urdf), options);
  EXPECT_EQ(vendor.nq(), ours.model.nq());
  if (vendor.nq() != ours.model.nq()) return;
  int meshes = 0;
  for (const Link& link : vendor.links())
    for (const Geometry& g : link.visuals) meshes += g.shape == Geometry::Shape::kMesh && g.mesh != nullptr;
  EXPECT_GT(meshes, 0) << "vendor meshes did not load through package://";

  RobotData od(ours.model), vd(vendor);
  ForwardKinematics(ours.model, od, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(ours.model.nq()));
  ForwardKinematics(vendor, vd, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(vendor.nq()));
  auto mjcf = pair.vendor_mjcf ? MjcfRanges(csi::testing::SharedData(pair.vendor_mjcf)) : decltype(MjcfRanges("")){};
  for (int i = 0; i < ours.model.nq(); ++i) {
    const Joint& o = ours.model.actuated_joint(i);
    const Joint& v = vendor.actuated_joint(i);
    EXPECT_EQ(o.name, v.name);
    int oj = ours.model.FindJoint(o.name), vj = vendor.FindJoint(v.name);
    Eigen::Vector3d oa = od.world_from_joint[oj].linear() * o.axis, va = vd.world_from_joint[vj].linear() * v.axis;
    EXPECT_GT(oa.dot(va), 0.999) << o.name << " axis " << oa.transpose() << " vs vendor " << va.transpose();
    Eigen::Vector3d op = od.world_from_joint[oj].translation(), vp = vd.world_from_joint[vj].translation();
    EXPECT_LT((op - vp).norm(), 0.01) << o.name << " at " << op.transpose() << " vs vendor " << vp.transpose();

    JointLimits reference = v.limits;
    std::string origin = "URDF";
    if (IsPlaceholder(v.limits) && mjcf.count(v.name)) {
      reference.lower = mjcf[v.name].first;
      reference.upper = mjcf[v.name].second;
      origin = "MJCF (URDF has placeholders)";
    }
    if (!reference.has_position_limits) {
      std::printf("  %-22s vendor %s joint is unlimited; ours [%.3f, %.3f]\n", o.name.c_str(), JointTypeName(v.type),
                  o.limits.lower, o.limits.upper);
      continue;
    }
    double tolerance = 0.05 * (reference.upper - reference.lower);
    EXPECT_NEAR(o.limits.lower, reference.lower, tolerance) << o.name << " lower vs vendor " << origin;
    EXPECT_NEAR(o.limits.upper, reference.upper, tolerance) << o.name << " upper vs vendor " << origin;
  }

  double om = ours.model.TotalMass(), vm = vendor.TotalMass();
  double oh = StandingHeight(ours.model, ours.DefaultPose()), vh = StandingHeight(vendor, ours.DefaultPose());
  std::printf("  %s: mass %.2f kg vs vendor %.2f kg (%+.1f %%); standing height %.3f m vs vendor %.3f m (%+.1f %%)\n",
              ours.config.name.c_str(), om, vm, 100 * (om / vm - 1), oh, vh, 100 * (oh / vh - 1));
  EXPECT_NEAR(om, vm, 0.10 * vm);
  EXPECT_NEAR(oh, vh, 0.05 * vh);
}

TEST(VendorUrdf, H1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  CompareWithVendor({"data/robots/h1/h1.yaml", "robots/h1_description/urdf/h1.urdf", nullptr});
}

TEST(VendorUrdf, AlienGo) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  CompareWithVendor({"data/robots/aliengo/aliengo.yaml", "robots/aliengo_description/urdf/aliengo.urdf", nullptr});
}

TEST(VendorUrdf, Bruce) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  CompareWithVendor({"data/robots/bruce/bruce.yaml", "robots/bruce/urdf/bruce.urdf", "robots/bruce/xml/bruce.xml"});
}

}  // namespace
}  // namespace csi::robot
