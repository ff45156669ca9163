// A robot the project ships (data/robots/NAME/NAME.yaml), loaded as the tools load it, for the
// tests of every layer above lib/robot.
#pragma once

#include <string>

#include "robot/robot_config.h"
#include "test_util.h"

namespace csi::testing {

inline robot::Robot LoadShippedRobot(const std::string& name) {
  return robot::LoadRobot(SourcePath("data/robots/" + name + "/" + name + ".yaml"), {}, false);
}

}  // namespace csi::testing
