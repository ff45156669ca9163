#include "env/fall_starts.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.h"

namespace csi::env {

FallStarts::FallStarts(const features::ReferenceMotions& references, int num_labels, int bin_frames, double smoothing)
    : num_labels_(num_labels), smoothing_(smoothing), bin_of_frame_(references.frames().size(), -1) {
  for (const features::ReferenceClip& clip : references.clips()) {
    for (int first = 0; first < clip.length; first += bin_frames) {
      const int frames = std::min(bin_frames, clip.length - first);
      for (int f = 0; f < frames; ++f) bin_of_frame_[clip.start + first + f] = static_cast<int>(bins_.size());
      bins_.push_back({clip.start + first, frames});
    }
  }
  rates_.assign(bins_.size() * num_labels_, 0.0);
}

void FallStarts::Record(int frame, int label, bool fell) {
  if (frame < 0 || frame >= static_cast<int>(bin_of_frame_.size()) || label < 0 || label >= num_labels_) return;
  double& rate = rates_[static_cast<size_t>(bin_of_frame_[frame]) * num_labels_ + label];
  rate += smoothing_ * ((fell ? 1.0 : 0.0) - rate);
  // Summed afresh: a running sum would drift from the rates over millions of updates.
  total_ = std::accumulate(rates_.begin(), rates_.end(), 0.0);
}

bool FallStarts::Draw(std::mt19937_64& rng, int* frame, int* label) const {
  if (total_ <= 0) return false;
  double u = std::uniform_real_distribution<double>(0.0, total_)(rng);
  size_t cell = 0;
  while (cell + 1 < rates_.size() && (u -= rates_[cell]) >= 0) ++cell;
  while (rates_[cell] <= 0) --cell;  // u's rounding past the last rate lands on the last cell that has one
  const auto [first, frames] = bins_[cell / num_labels_];
  *frame = first + std::uniform_int_distribution<int>(0, frames - 1)(rng);
  *label = static_cast<int>(cell % num_labels_);
  return true;
}

void FallStarts::Restore(const std::vector<double>& rates) {
  if (rates.size() != rates_.size()) {
    throw core::FormatError(std::to_string(rates.size()) + " fall-start rates for " + std::to_string(rates_.size()) +
                                " cells",
                            "resume with the dataset and --fall_start_bin_s the run had");
  }
  rates_ = rates;
  total_ = std::accumulate(rates_.begin(), rates_.end(), 0.0);
}

}  // namespace csi::env
