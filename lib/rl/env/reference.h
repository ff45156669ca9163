// Reference clips of a dataset (or one motion) as kinematic states, for episode starts and for
// the discriminator's real samples.
#pragma once

#include <string>
#include <vector>

#include "formats/artifact.h"
#include "rl/env/features.h"

namespace csi::rl {

struct ReferenceClip {
  int start = 0, length = 0;  // frames into ReferenceMotions::frames
  int label = 0;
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

}  // namespace csi::rl
