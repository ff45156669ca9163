// Acclaim ASF skeletons and AMC motions (the CMU originals); assimp reads neither.
#pragma once

#include <string>

#include "mocap/clip.h"

namespace csi::mocap {

// One joint per bone, placed at the bone's start, plus `<bone>_end` joints at the tips of leaf
// bones. Lengths are Acclaim inches times the `:units length` multiplier and come out in metres;
// `angle deg|rad` is honoured, as are per-bone `axis` (with its rotation order) and `dof`
// subsets. AMC files carry no rate, hence `fps`. Throws InputError / FormatError with the line.
Clip ImportAsfAmc(const std::string& asf_path, const std::string& amc_path, double fps);

}  // namespace csi::mocap
