#include "policy/motion_encoder.h"

#include "core/error.h"

namespace csi::policy {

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

EncodedWindows EncodeRandomWindows(const ReferenceWindows& windows, MotionEncoder encoder,
                                   const RunningNormalizer& states, int64_t count, int label, std::mt19937_64& rng) {
  auto [ends, clips] = windows.RandomEnds(count, label, rng);
  torch::NoGradGuard no_grad;
  return {encoder->forward(windows.Windows(ends, states)), clips};
}

}  // namespace csi::policy
