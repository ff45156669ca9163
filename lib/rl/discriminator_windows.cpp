#include "rl/discriminator_windows.h"

#include <algorithm>

#include "core/error.h"
#include "features/features.h"

namespace csi::rl {

ReferenceTransitions BuildReferenceTransitions(const robot::Robot& robot, const features::ReferenceMotions& refs, int states) {
  if (states < 2) {
    throw core::UsageError("--discriminator_states " + std::to_string(states) + " must be >= 2",
                           "2 is the paper's transition (s_t, s_t+1)");
  }
  features::ReferenceWindowRows rows = features::BuildReferenceWindowRows(robot, refs, states);
  std::vector<int> windows_of_label(refs.label_names().size(), 0);
  for (int64_t label : rows.label) {
    if (label >= 0 && label < static_cast<int64_t>(windows_of_label.size())) ++windows_of_label[label];
  }
  for (size_t l = 0; l < windows_of_label.size(); ++l) {
    if (windows_of_label[l] == 0) {
      throw core::UsageError("skill '" + refs.label_names()[l] + "' has no clip of " + std::to_string(states) +
                                 " frames: its discriminator would see no reference",
                             states > 2 ? "lower --discriminator_states" : "give the skill a clip of two frames or more");
    }
  }
  if (rows.rows() == 0) throw core::FormatError("the dataset holds no transitions (clips of one frame?)");
  const auto m = static_cast<int64_t>(rows.rows());
  return {torch::from_blob(rows.data.data(), {m, int64_t{rows.width}}, torch::kFloat).clone(),
          torch::tensor(rows.label, torch::kLong), torch::tensor(rows.frame, torch::kLong)};
}

torch::Tensor LastTransition(const torch::Tensor& windows, int64_t state_size) {
  return windows.slice(1, windows.size(1) - 2 * state_size, windows.size(1));
}

torch::Tensor NormalizeWindows(const torch::Tensor& windows, const policy::RunningNormalizer& states) {
  const int64_t ds = states.mean.size(0);
  return states.Normalize(windows.reshape({-1, ds})).view(windows.sizes());
}

StateHistory::StateHistory(int64_t envs, int64_t state_size, int states)
    : ds_(state_size), states_(states), history_(torch::zeros({envs, (states - 1) * state_size})), fresh_(envs, 1) {}

torch::Tensor StateHistory::Step(const torch::Tensor& state, const torch::Tensor& next_state, const std::vector<uint8_t>& ended) {
  torch::NoGradGuard no_grad;
  // The newest history state is s_t itself (bit for bit, whatever the environment reports), so
  // that K = 2 gives exactly (s_t, s_t+1).
  history_.slice(1, (states_ - 2) * ds_).copy_(state);
  for (int64_t i = 0; i < history_.size(0); ++i) {
    if (fresh_[i]) history_[i].copy_(state[i].repeat({states_ - 1}));
    fresh_[i] = ended[i];
  }
  torch::Tensor windows = torch::cat({history_, next_state}, -1);
  history_.copy_(windows.slice(1, ds_));
  return windows;
}

void StateHistory::Seed(int64_t i, const torch::Tensor& states) {
  torch::NoGradGuard no_grad;
  history_[i].copy_(states.reshape({-1}));
  fresh_[i] = 0;
}

ReferenceHistory::ReferenceHistory(const robot::Robot& robot, const features::ReferenceMotions& refs, int states)
    : states_(states), clip_start_(refs.frames().size(), 0) {
  const int ds = features::DiscriminatorStateSize(robot);
  const auto frames = static_cast<int64_t>(refs.frames().size());
  frame_states_ = torch::zeros({frames, ds});
  for (int64_t f = 0; f < frames; ++f) {
    features::DiscriminatorState(robot, refs.frames()[f], frame_states_[f].data_ptr<float>());
  }
  for (const auto& clip : refs.clips()) {
    for (int f = clip.start; f < clip.start + clip.length; ++f) clip_start_[f] = clip.start;
  }
}

torch::Tensor ReferenceHistory::Before(int frame) const {
  std::vector<int64_t> rows;
  for (int k = states_ - 2; k >= 0; --k) rows.push_back(std::max(frame - k, clip_start_[frame]));
  return frame_states_.index_select(0, torch::tensor(rows, torch::kLong));
}

torch::Tensor StateHistory::fresh() const {
  return torch::tensor(std::vector<int64_t>(fresh_.begin(), fresh_.end()), torch::kLong).to(torch::kUInt8);
}

void StateHistory::Restore(const torch::Tensor& history, const torch::Tensor& fresh) {
  history_.copy_(history);
  auto f = fresh.to(torch::kLong).contiguous();
  for (int64_t i = 0; i < f.size(0); ++i) fresh_[i] = static_cast<uint8_t>(f.data_ptr<int64_t>()[i]);
}

}  // namespace csi::rl
