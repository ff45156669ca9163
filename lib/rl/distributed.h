// Data-parallel training over processes and machines with MPI, as OpenAI baselines did for
// PPO: every rank steps its own environments, gradients are averaged with one allreduce per
// update, normaliser statistics are merged exactly, rank 0 writes logs and checkpoints.
// Launched without mpirun (or built without OpenMPI) it is one rank and every call is a no-op.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

#include "policy/networks.h"

namespace csi::rl {

class Distributed {
 public:
  // The process group of this job: MPI is initialised on the first call when the process was
  // started by mpirun (OMPI_COMM_WORLD_SIZE / PMI_SIZE set) and finalised at exit.
  static Distributed& World();
  // One rank, no MPI (tests, tools that never communicate).
  static Distributed& Single();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  // Replaces every gradient by its mean over the ranks (one flattened allreduce).
  void AverageGradients(const std::vector<torch::Tensor>& parameters) const;
  // Rank 0's values into every rank's tensors, in place (parameters, buffers, normalisers).
  void Broadcast(const std::vector<torch::Tensor>& tensors) const;
  // Element-wise sums over the ranks, in place.
  void Sum(std::vector<double>* values) const;
  // Mean and unbiased standard deviation of the elements of x over all ranks.
  std::pair<double, double> MeanStd(const torch::Tensor& x) const;
  // Waits until every rank got here.
  void Barrier() const;
  // True on every rank when `flag` is true on any (an interrupt seen by one rank stops all).
  bool Any(bool flag) const;
  // Ends every rank of the job with `code` (a rank that fails must not leave the others
  // waiting in an allreduce).
  [[noreturn]] void Abort(int code) const;
  // Seconds spent in collective calls so far (for the log's allreduce column).
  double communication_seconds() const { return seconds_; }

 private:
  Distributed(int rank, int size) : rank_(rank), size_(size) {}
  int rank_ = 0, size_ = 1;
  mutable double seconds_ = 0;
};

// Adds every rank's batch [B, size] to `normalizer`: the merged moments are exactly those of the
// concatenated batches (count, sums and sums of squares in double), so all ranks keep the same
// statistics. One rank: RunningNormalizer::Update.
void UpdateNormalizer(policy::RunningNormalizer* normalizer, const torch::Tensor& batch, const Distributed& ranks);

}  // namespace csi::rl
