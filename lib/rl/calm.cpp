#include "rl/calm.h"

#include "core/error.h"
#include "core/random_state.h"

namespace csi::rl {

torch::Tensor NormalizeLatent(const torch::Tensor& z) { return z / z.norm(2, -1, true).clamp_min(1e-8); }

MotionEncoderImpl::MotionEncoderImpl(int64_t window_width, const CalmOptions& options) {
  mlp = register_module("mlp", Mlp(window_width, options.encoder_hidden, options.latent));
}

torch::Tensor MotionEncoderImpl::forward(const torch::Tensor& windows) { return NormalizeLatent(mlp->forward(windows)); }

ReferenceWindows::ReferenceWindows(const robot::Robot& robot, const features::ReferenceMotions& references, int window)
    : clips_(references.clips()), window_(window) {
  if (window < 2) throw core::UsageError("CALM window of " + std::to_string(window) + " states: need at least 2");
  const int ds = features::DiscriminatorStateSize(robot);
  const int64_t frames = static_cast<int64_t>(references.frames().size());
  std::vector<float> data(static_cast<size_t>(frames) * ds);
  for (int64_t f = 0; f < frames; ++f) features::DiscriminatorState(robot, references.frames()[f], &data[f * ds]);
  states_ = torch::from_blob(data.data(), {frames, ds}, torch::kFloat).clone();
  clip_of_frame_.assign(frames, 0);
  for (size_t c = 0; c < clips_.size(); ++c) {
    for (int f = clips_[c].start; f < clips_[c].start + clips_[c].length; ++f) clip_of_frame_[f] = static_cast<int>(c);
  }
}

torch::Tensor ReferenceWindows::Windows(const torch::Tensor& end_frames, const RunningNormalizer& states) const {
  const int64_t b = end_frames.size(0);
  std::vector<int64_t> index(static_cast<size_t>(b) * window_);
  auto ends = end_frames.to(torch::kLong).contiguous();
  for (int64_t i = 0; i < b; ++i) {
    const int64_t end = ends.data_ptr<int64_t>()[i];
    const int64_t first = clips_[clip_of_frame_[end]].start;
    for (int k = 0; k < window_; ++k) index[i * window_ + k] = std::max(first, end - (window_ - 1) + k);
  }
  torch::Tensor picked = states_.index_select(0, torch::tensor(index, torch::kLong));
  return states.Normalize(picked).view({b, window_width()});
}

std::pair<torch::Tensor, torch::Tensor> ReferenceWindows::RandomEnds(int64_t count, int label, std::mt19937_64& rng) const {
  std::vector<int> candidates;
  for (size_t c = 0; c < clips_.size(); ++c)
    if (label < 0 || clips_[c].label == label) candidates.push_back(static_cast<int>(c));
  if (candidates.empty()) throw core::UsageError("no reference clip has label " + std::to_string(label));
  std::vector<int64_t> ends(count), clips(count);
  for (int64_t i = 0; i < count; ++i) {
    const int c = candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(rng)];
    ends[i] = clips_[c].start + std::uniform_int_distribution<int>(0, clips_[c].length - 1)(rng);
    clips[i] = c;
  }
  return {torch::tensor(ends, torch::kLong), torch::tensor(clips, torch::kLong)};
}

torch::Tensor ReferenceWindows::Shifted(const torch::Tensor& end_frames, const torch::Tensor& shifts) const {
  auto ends = end_frames.to(torch::kLong).contiguous();
  auto by = shifts.to(torch::kLong).contiguous();
  std::vector<int64_t> out(ends.size(0));
  for (int64_t i = 0; i < ends.size(0); ++i) {
    const int64_t end = ends.data_ptr<int64_t>()[i];
    out[i] = std::max<int64_t>(clips_[clip_of_frame_[end]].start, end - by.data_ptr<int64_t>()[i]);
  }
  return torch::tensor(out, torch::kLong);
}

torch::Tensor EncoderRegularization(const torch::Tensor& z, const torch::Tensor& z_overlap, const torch::Tensor& clips) {
  torch::Tensor align = (z - z_overlap).pow(2).sum(-1).mean();
  torch::Tensor distance = torch::cdist(z, z).pow(2);                       // [B, B]
  torch::Tensor different = clips.unsqueeze(0) != clips.unsqueeze(1);      // pairs from different clips
  if (!different.any().item<bool>()) return align;
  torch::Tensor uniform = torch::exp(-2.0 * distance.masked_select(different)).mean().log();
  return align + uniform;
}

CalmLatents::CalmLatents(const ReferenceWindows& windows, MotionEncoder encoder, const CalmOptions& options,
                         int64_t envs, uint64_t seed)
    : windows_(windows),
      encoder_(std::move(encoder)),
      options_(options),
      latents_(torch::zeros({envs, options.latent})),
      hold_(envs, 0),
      labels_(envs, 0),
      rng_(seed) {}

void CalmLatents::Refresh(const std::vector<int64_t>& which, const RunningNormalizer& states) {
  if (which.empty()) return;
  auto [ends, clips] = windows_.RandomEnds(static_cast<int64_t>(which.size()), -1, rng_);
  torch::NoGradGuard no_grad;
  torch::Tensor z = encoder_->forward(windows_.Windows(ends, states));
  const int64_t* clip = clips.data_ptr<int64_t>();  // RandomEnds' own contiguous tensor
  for (size_t k = 0; k < which.size(); ++k) {
    latents_[which[k]].copy_(z[k]);
    hold_[which[k]] = std::uniform_int_distribution<int>(options_.hold_min, options_.hold_max)(rng_);
    labels_[which[k]] = windows_.label_of_clip(static_cast<int>(clip[k]));
  }
}

void CalmLatents::RefreshAll(const RunningNormalizer& states) {
  std::vector<int64_t> all(hold_.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int64_t>(i);
  Refresh(all, states);
}

void CalmLatents::Step(const std::vector<uint8_t>& ended, const RunningNormalizer& states) {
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
