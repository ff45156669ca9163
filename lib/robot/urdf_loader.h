// URDF (via urdfdom) into a RobotModel; package:// URIs resolve through package paths.
#pragma once

#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace csi::robot {

struct UrdfOptions {
  // Directories searched for `package://NAME/...`: DIR/NAME, or DIR itself when its last
  // component is NAME. ROS_PACKAGE_PATH entries are appended.
  std::vector<std::string> package_paths;
  // q order by joint name. Empty: every movable joint in tree order. Movable joints not listed
  // are locked at 0 (turned fixed), e.g. BRUCE's arms when only its legs are modelled.
  std::vector<std::string> actuated_joints;
  bool floating_base = true;
  bool load_meshes = true;
};

// Throws InputError (missing file or mesh) or FormatError (malformed URDF, unknown joint names).
RobotModel LoadUrdf(const std::string& path, const UrdfOptions& options);

// Resolves `package://`, `file://` and relative URIs (relative to `base_dir`).
std::string ResolveUri(const std::string& uri, const std::string& base_dir, const std::vector<std::string>& package_paths);

}  // namespace csi::robot
