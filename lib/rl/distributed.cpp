#include "rl/distributed.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>

#ifdef CSI_WITH_MPI
#include <mpi.h>
#endif

namespace csi::rl {
#ifdef CSI_WITH_MPI
namespace {

bool LaunchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

struct Timer {
  explicit Timer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Timer() { *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace
#endif

Distributed& Distributed::Single() {
  static Distributed single(0, 1);
  return single;
}

Distributed& Distributed::World() {
#ifdef CSI_WITH_MPI
  static Distributed* world = [] {
    if (!LaunchedByMpirun()) return &Single();
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    // A failed collective (a dead peer) ends the job instead of returning an error code.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::atexit([] {
      int finalized = 0;
      MPI_Finalized(&finalized);
      if (!finalized) MPI_Finalize();
    });
    return new Distributed(rank, size);
  }();
  return *world;
#else
  return Single();
#endif
}

void Distributed::AverageGradients(const std::vector<torch::Tensor>& parameters) const {
  if (size_ == 1) return;
#ifdef CSI_WITH_MPI
  Timer timer(&seconds_);
  std::vector<torch::Tensor> grads;
  for (const auto& p : parameters) {
    grads.push_back(p.grad().defined() ? p.grad().flatten() : torch::zeros({p.numel()}, p.options()));
  }
  torch::Tensor flat = torch::cat(grads).to(torch::kCPU).contiguous();
  MPI_Allreduce(MPI_IN_PLACE, flat.data_ptr<float>(), static_cast<int>(flat.numel()), MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD);
  flat.div_(static_cast<float>(size_));
  int64_t at = 0;
  for (const auto& p : parameters) {
    torch::Tensor mean = flat.slice(0, at, at + p.numel()).view_as(p).to(p.device());
    if (p.grad().defined()) p.mutable_grad().copy_(mean);
    else p.mutable_grad() = mean.clone();
    at += p.numel();
  }
#endif
}

void Distributed::Broadcast(const std::vector<torch::Tensor>& tensors) const {
  if (size_ == 1) return;
#ifdef CSI_WITH_MPI
  Timer timer(&seconds_);
  torch::NoGradGuard no_grad;
  for (const auto& t : tensors) {
    torch::Tensor cpu = t.to(torch::kCPU).to(torch::kDouble).contiguous();
    MPI_Bcast(cpu.data_ptr<double>(), static_cast<int>(cpu.numel()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    t.copy_(cpu.to(t.dtype()).to(t.device()));
  }
#endif
}

void Distributed::Sum(std::vector<double>* values) const {
  if (size_ == 1 || values->empty()) return;
#ifdef CSI_WITH_MPI
  Timer timer(&seconds_);
  MPI_Allreduce(MPI_IN_PLACE, values->data(), static_cast<int>(values->size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
#endif
}

std::pair<double, double> Distributed::MeanStd(const torch::Tensor& x) const {
  torch::Tensor d = x.to(torch::kDouble);
  std::vector<double> moments = {static_cast<double>(x.numel()), d.sum().item<double>(), d.pow(2).sum().item<double>()};
  Sum(&moments);
  const double n = moments[0], mean = moments[1] / n;
  const double var = n > 1 ? std::max(0.0, (moments[2] - n * mean * mean) / (n - 1)) : 0.0;
  return {mean, std::sqrt(var)};
}

void Distributed::Barrier() const {
  std::vector<double> nothing = {0.0};
  Sum(&nothing);
}

bool Distributed::Any(bool flag) const {
  std::vector<double> v = {flag ? 1.0 : 0.0};
  Sum(&v);
  return v[0] > 0;
}

void Distributed::Abort(int code) const {
#ifdef CSI_WITH_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

void UpdateNormalizer(policy::RunningNormalizer* normalizer, const torch::Tensor& batch, const Distributed& ranks) {
  if (ranks.size() == 1) return normalizer->Update(batch);
  torch::NoGradGuard no_grad;
  const int64_t width = normalizer->mean.size(0);
  torch::Tensor d = batch.to(torch::kDouble);
  std::vector<double> moments(1 + 2 * width);
  moments[0] = static_cast<double>(batch.size(0));
  torch::Tensor sums = d.sum(0), squares = d.pow(2).sum(0);
  std::copy(sums.data_ptr<double>(), sums.data_ptr<double>() + width, moments.begin() + 1);
  std::copy(squares.data_ptr<double>(), squares.data_ptr<double>() + width, moments.begin() + 1 + width);
  ranks.Sum(&moments);
  const double n = moments[0];
  if (n == 0) return;
  torch::Tensor all_sums = torch::tensor(std::vector<double>(moments.begin() + 1, moments.begin() + 1 + width));
  torch::Tensor all_squares = torch::tensor(std::vector<double>(moments.begin() + 1 + width, moments.end()));
  normalizer->Merge(n, (all_sums / n).to(torch::kFloat),
                    (all_squares / n - (all_sums / n).pow(2)).clamp_min(0.0).to(torch::kFloat));
}

}  // namespace csi::rl
