// csi-sim2sim: an exported controller (csi-export's ONNX and its deploy config) rolled out by
// csi-rollout's protocol in a second simulator, MuJoCo (or Bullet, for the side-by-side), and
// driven as a deployer drives it: the graph runs in OpenCV's DNN module, and the deploy config
// is the authority on joints, default pose, gains, torque limits, rates, action scale and world.
// It writes the trajectories artifact csi-rollout writes, so csi-match, csi-check and
// csi-render judge it unchanged.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "formats/artifact.h"
#include "policy/rollout.h"

namespace csi::deploy {

struct Sim2SimOptions {
  std::string policy;          // policy.onnx
  std::string deploy_config;   // default: the policy's path with .yaml
  std::string simulator = "mujoco";
  policy::RolloutOptions rollout;  // output, trajectories, steps, schedule, starts, seed (no checkpoint)

  void Register(CLI::App& app);
};

formats::Artifact Sim2Sim(const Sim2SimOptions& options);
void RunSim2Sim(const Sim2SimOptions& options);

}  // namespace csi::deploy
