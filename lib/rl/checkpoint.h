// Checkpoints: the actor-critic, the discriminator and the normalisers in a libtorch archive
// (NAME.pt), and a JSON sidecar (NAME.pt.json) with the artifact header and what is needed to
// rebuild the networks (sizes, method, labels, robot, state layout).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rl/networks.h"
#include "rl/ppo.h"

namespace csi::rl {

struct Checkpoint {
  nlohmann::json header;
  ActorCritic model{nullptr};
  Mlp discriminator{nullptr};
  RunningNormalizer observations, states;
};

// Writes both files atomically (tmp + rename).
void SaveCheckpoint(const std::string& path, const Checkpoint& checkpoint);
// Reads both; InputError when missing, FormatError when the sidecar is broken or newer.
Checkpoint LoadCheckpoint(const std::string& path);

}  // namespace csi::rl
