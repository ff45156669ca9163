// One rank's training run (rsl_rl's OnPolicyRunner): the loop that ties the environments, the
// rollout storage, PPO, the discriminator, the conditioning and the run directory together.
// csi-train's RunTraining (rl/train.h) calls it on every rank; nothing else does.
#pragma once

#include "env/env.h"
#include "rl/distributed.h"
#include "rl/train.h"

namespace csi::rl {

// The environment `options` train in (rollouts and checkpoint headers record it); UsageError
// for a --dr_observation_noise entry that is not FIELD=SCALE. TrainOptions::Check bounds it.
env::EnvOptions EnvOptionsFrom(const TrainOptions& options);

// Trains `options` on this rank of `ranks` to options.iterations, writing the run directory
// from rank 0; throws core::Error (usage, format, numerical, interrupted) as csi-train reports.
void TrainOnThisRank(const TrainOptions& options, const Distributed& ranks);

}  // namespace csi::rl
