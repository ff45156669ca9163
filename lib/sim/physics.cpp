#include "core/error.h"
#include "sim/simulation.h"
#ifdef CSI_HAVE_MUJOCO
#include "sim/mujoco_simulation.h"
#endif

namespace csi::sim {

std::unique_ptr<Physics> MakePhysics(const std::string& simulator, const robot::Robot& robot, const SimOptions& options) {
  if (simulator == "bullet") return std::make_unique<Simulation>(robot, options);
  if (simulator == "mujoco") {
#ifdef CSI_HAVE_MUJOCO
    return std::make_unique<MujocoSimulation>(robot, options);
#else
    throw core::FailureError("this build of csi has no MuJoCo", "install libmujoco-dev (scripts/install-deps.sh) and rebuild");
#endif
  }
  throw core::UsageError("--simulator '" + simulator + "' is neither bullet nor mujoco", "bullet trains; mujoco checks an exported policy");
}

}  // namespace csi::sim
