// Triangle meshes (STL, DAE, OBJ, ...) through assimp, in the file's own axes and units.
#pragma once

#include <memory>
#include <string>

#include "robot/robot_model.h"

namespace csi::robot {

// All meshes of the file's node tree with node transforms applied, scaled by `scale`.
// COLLADA files keep their own up axis (as ROS tools read them). Throws InputError when the
// file is missing, FormatError when assimp cannot parse it.
std::shared_ptr<const Mesh> LoadMesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace csi::robot
