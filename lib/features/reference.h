// Reference clips of a dataset (or one motion) as kinematic states, for episode starts and for
// the discriminator's real samples.
#pragma once

#include <string>
#include <vector>

#include "formats/artifact.h"
#include "features/features.h"

namespace csi::features {

struct ReferenceClip {
  int start = 0, length = 0;  // frames into ReferenceMotions::frames
  int label = 0;
  bool loop = false;          // the dataset's clip_loop: it may be played cyclically
};

class ReferenceMotions {
 public:
  // From a `dataset` or `motion` artifact of this robot; FormatError when joints differ.
  ReferenceMotions(const robot::Robot& robot, const formats::Artifact& artifact);

  const std::vector<KinematicState>& frames() const { return frames_; }
  const std::vector<ReferenceClip>& clips() const { return clips_; }
  const std::vector<std::string>& label_names() const { return label_names_; }
  double fps() const { return fps_; }

 private:
  std::vector<KinematicState> frames_;
  std::vector<ReferenceClip> clips_;
  std::vector<std::string> label_names_;
  double fps_ = 0;
};

// Every window of `states` (>= 2) consecutive frames inside one clip, as discriminator states
// s_f .. s_f+states-1 side by side: the discriminator's real samples (rl, states = K) and the
// reference transitions csi-match compares rollouts against (eval, states = 2). Clips shorter
// than `states` frames give no window.
struct ReferenceWindowRows {
  int width = 0;               // states * DiscriminatorStateSize
  std::vector<float> data;     // rows() x width, row-major
  std::vector<int> clip;       // each row's clip, into ReferenceMotions::clips
  std::vector<int64_t> label;  // that clip's label
  std::vector<int64_t> frame;  // the frame of the row's s_t (its next-to-last state), into frames
  size_t rows() const { return clip.size(); }
};
ReferenceWindowRows BuildReferenceWindowRows(const robot::Robot& robot, const ReferenceMotions& refs, int states);

}  // namespace csi::features
