// Checkpoints: the actor-critic, the discriminator and the normalisers in a libtorch archive
// (NAME.pt), and a JSON sidecar (NAME.pt.json) with the artifact header and what is needed to
// rebuild the networks (sizes, method, labels, robot, state layout). Training checkpoints also
// hold the two Adam states, so that `csi-train --resume` continues the optimisation.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "policy/motion_encoder.h"
#include "policy/networks.h"

namespace csi::policy {

struct Checkpoint {
  nlohmann::json header;
  ActorCritic model{nullptr};
  Mlp discriminator{nullptr};
  MotionEncoder motion_encoder{nullptr};  // CALM only
  RunningNormalizer observations, states;
  // Saved when set; absent from checkpoints written before --resume existed.
  torch::optim::Adam* policy_optimizer = nullptr;
  torch::optim::Adam* discriminator_optimizer = nullptr;
};

// Writes both files atomically (tmp + rename).
void SaveCheckpoint(const std::string& path, const Checkpoint& checkpoint);
// Reads both; InputError when missing, FormatError when the sidecar is broken or newer (the
// sidecar alone: formats::ReadCheckpointHeader).
Checkpoint LoadCheckpoint(const std::string& path);
// FormatError unless the checkpoint's policy observes `observation_size` values, the size of
// this build's features::PolicyObservation for the robot: checkpoints written before the observation
// gained the root angular velocity (3 fewer) are refused here with a hint instead of failing
// inside the first forward pass.
void CheckObservationSize(const nlohmann::json& header, int64_t observation_size, const std::string& path);
// Copies a loaded checkpoint's weights into networks of the same shape, and the Adam states
// saved with it into the optimisers (over those networks' parameters). Returns false when the
// checkpoint holds no optimiser states (the optimisers are then left fresh).
// CALM's motion encoder comes back too when `encoder` is given.
bool RestoreTrainingState(const std::string& path, const Checkpoint& from, ActorCritic& model, Mlp& discriminator,
                          torch::optim::Adam& policy_optimizer, torch::optim::Adam& discriminator_optimizer,
                          MotionEncoder* encoder = nullptr);
// Fine-tuning (csi-train --init): a loaded checkpoint's weights into networks whose skills are
// its skills and possibly more; its label j is label new_index[j] of the `labels` now. A new
// label k starts as the checkpoint's label start_as[k] (its input columns copied: the policy
// first moves as that skill does), or, where that is -1, with the networks' fresh columns.
// FormatError when a tensor differs by more than the labels. Not for CALM (no labels).
void InitialiseFrom(const Checkpoint& from, const std::vector<int64_t>& new_index, int64_t labels, ActorCritic& model,
                    Mlp& discriminator, const std::vector<int64_t>& start_as = {});
// Policy and value, discriminator, and CALM's motion encoder (null for the other methods).
struct Networks {
  ActorCritic model{nullptr};
  Mlp discriminator{nullptr};
  MotionEncoder motion_encoder{nullptr};
};
// The networks a checkpoint header describes (sizes, method), untrained.
Networks BuildNetworks(const nlohmann::json& header);

}  // namespace csi::policy
