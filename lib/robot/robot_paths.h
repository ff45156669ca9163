// Where the robot yaml that a checkpoint, a deploy config or a trajectories artifact records
// lies. A path inside this build's source tree is recorded relative to it
// (data/robots/h1/h1_fixed.yaml), so that a shipped model names its robot on any clone and the
// mounted H1 is not mistaken for the floating one of the same name.
#pragma once

#include <string>

namespace csi::robot {

// `path` relative to the source tree when it lies inside it, else absolute.
std::string PortableRobotPath(const std::string& path);

// The yaml to load for a record of robot `name`: `recorded` (a PortableRobotPath) when it
// exists under the working directory or the source tree; else, with a warning when it was
// given, ShippedRobotPath(name) (records written before robot_config existed).
std::string RecordedRobotPath(const std::string& name, const std::string& recorded);

}  // namespace csi::robot
