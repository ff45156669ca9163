#include "rl/calm.h"

#include "core/error.h"
#include "core/random_state.h"

namespace csi::rl {

torch::Tensor EncoderRegularization(const torch::Tensor& z, const torch::Tensor& z_overlap, const torch::Tensor& clips) {
  torch::Tensor align = (z - z_overlap).pow(2).sum(-1).mean();
  torch::Tensor distance = torch::cdist(z, z).pow(2);                       // [B, B]
  torch::Tensor different = clips.unsqueeze(0) != clips.unsqueeze(1);      // pairs from different clips
  if (!different.any().item<bool>()) return align;
  torch::Tensor uniform = torch::exp(-2.0 * distance.masked_select(different)).mean().log();
  return align + uniform;
}

CalmLatents::CalmLatents(const policy::ReferenceWindows& windows, policy::MotionEncoder encoder, const policy::CalmOptions& options,
                         int64_t envs, uint64_t seed)
    : windows_(windows),
      encoder_(std::move(encoder)),
      options_(options),
      latents_(torch::zeros({envs, options.latent})),
      hold_(envs, 0),
      labels_(envs, 0),
      rng_(seed) {}

void CalmLatents::Refresh(const std::vector<int64_t>& which, const policy::RunningNormalizer& states) {
  if (which.empty()) return;
  auto [z, clips] = policy::EncodeRandomWindows(windows_, encoder_, states, static_cast<int64_t>(which.size()), -1, rng_);
  const int64_t* clip = clips.data_ptr<int64_t>();  // RandomEnds' own contiguous tensor
  for (size_t k = 0; k < which.size(); ++k) {
    latents_[which[k]].copy_(z[k]);
    hold_[which[k]] = std::uniform_int_distribution<int>(options_.hold_min, options_.hold_max)(rng_);
    labels_[which[k]] = windows_.label_of_clip(static_cast<int>(clip[k]));
  }
}

void CalmLatents::RefreshAll(const policy::RunningNormalizer& states) {
  std::vector<int64_t> all(hold_.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int64_t>(i);
  Refresh(all, states);
}

void CalmLatents::Step(const std::vector<uint8_t>& ended, const policy::RunningNormalizer& states) {
  std::vector<int64_t> expired;
  for (size_t i = 0; i < hold_.size(); ++i) {
    if (--hold_[i] <= 0 || ended[i]) expired.push_back(static_cast<int64_t>(i));
  }
  Refresh(expired, states);
}

CalmLatents::Snapshot CalmLatents::Save() const {
  return {latents_.clone(), std::vector<int64_t>(hold_.begin(), hold_.end()),
          std::vector<int64_t>(labels_.begin(), labels_.end()), core::RandomStateText(rng_)};
}

void CalmLatents::Restore(const Snapshot& snapshot) {
  const size_t n = hold_.size();
  if (snapshot.latents.sizes() != latents_.sizes() || snapshot.hold.size() != n || snapshot.labels.size() != n) {
    throw core::FormatError("the training state's CALM latents are for another environment count or latent size",
                            "resume with the run's own --num_envs");
  }
  latents_.copy_(snapshot.latents);
  for (size_t i = 0; i < n; ++i) {
    hold_[i] = static_cast<int>(snapshot.hold[i]);
    labels_[i] = static_cast<int>(snapshot.labels[i]);
  }
  rng_ = core::RandomStateFromText(snapshot.rng, "the training state's latent stream");
}

}  // namespace csi::rl
