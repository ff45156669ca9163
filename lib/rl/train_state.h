// What a checkpoint leaves out but an exact continuation needs: every environment (Bullet state,
// label, step count, previous action, random stream), the trainer's random generators, the
// replay buffer and CALM's latents. Each rank writes one such file beside the checkpoint
// (checkpoint_N.state.pt, or checkpoint_N.state.rR.pt with several ranks); csi-train keeps only
// the latest, since the replay buffer can run to hundreds of MB.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rl/calm.h"
#include "env/env.h"

namespace csi::rl {

struct TrainState {
  // format "train_state", format_version, iteration, and what must match for the continuation
  // to be exact: num_envs (this rank's), ranks, rank, replay_size, method.
  nlohmann::json header;
  std::vector<env::EnvSnapshot> envs;
  long blow_ups = 0;
  torch::Tensor generator;          // the trainer's CPU generator (Generator::get_state)
  torch::Tensor default_generator;  // torch's global CPU generator
  torch::Tensor replay, replay_labels;  // the filled rows of the replay buffer
  int64_t replay_next = 0;              // where the ring buffer writes next
  // CALM only: each env's latent, steps left to hold it, its clip's skill, and the latent RNG.
  std::optional<CalmLatents::Snapshot> calm;
  // --discriminator_states K > 2 only: each env's last K - 1 states and whether its next window
  // starts afresh (rl/discriminator_windows.h).
  torch::Tensor history, history_fresh;
  // --adjust_ratio > 0 only: the skill probabilities the environments draw from.
  std::vector<double> label_weights;
  // --style_termination_steps > 0 only: each env's run of steps with a low style reward.
  torch::Tensor low_style_steps;
  // --fall_start_share > 0 only: every cell's fall rate (env/fall_starts.h).
  std::vector<double> fall_start_rates;
};

// The state file of checkpoint `iteration` for `rank` of `ranks`.
std::string TrainStatePath(const std::string& run_dir, int iteration, int rank, int ranks);
// Atomic (tmp + rename).
void SaveTrainState(const std::string& path, const TrainState& state);
// FormatError when the file is not a readable training state.
TrainState LoadTrainState(const std::string& path);

}  // namespace csi::rl
