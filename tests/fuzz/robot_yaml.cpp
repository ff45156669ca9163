// Fuzz target: a robot yaml (gains, limits, end-effectors, mirror table).
#include "fuzz_util.h"
#include "robot/robot_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".yaml");
  csi::fuzz::Expect([&] { csi::robot::LoadRobotConfig(path); });
  return 0;
}
