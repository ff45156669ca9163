// One PPO update, one discriminator step and one normaliser update on a fixed batch, each rank
// taking its share of the rows, as csi-train does under mpirun. Rank 0 writes every resulting
// parameter: 2 ranks x M/2 rows must give what 1 rank x M rows gives (tests/tools/mpi_test.sh).
//   mpi_equivalence OUT.txt            (under mpirun -np 1 or 2)
//   mpi_equivalence --compare A B TOL  exit 0 when every value agrees within TOL (relative)
//   mpi_equivalence --has_mpi          exit 0 when built with MPI
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "rl/distributed.h"
#include "rl/losses.h"
#include "rl/ppo.h"

using namespace csi::rl;
namespace policy = csi::policy;

namespace {

int Compare(const char* a_path, const char* b_path, double tolerance) {
  std::ifstream a(a_path), b(b_path);
  double x = 0, y = 0, worst = 0;
  long n = 0;
  while (a >> x) {
    if (!(b >> y)) { std::printf("%s has fewer values than %s\n", b_path, a_path); return 1; }
    worst = std::max(worst, std::abs(x - y) / (1e-3 + std::abs(x)));
    ++n;
  }
  if (b >> y) { std::printf("%s has more values than %s\n", b_path, a_path); return 1; }
  std::printf("%ld values, largest relative difference %.3g (tolerance %.3g)\n", n, worst, tolerance);
  return n > 0 && worst <= tolerance ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--has_mpi") {
#ifdef CSI_WITH_MPI
    return 0;
#else
    return 1;
#endif
  }
  if (argc == 5 && std::string(argv[1]) == "--compare") return Compare(argv[2], argv[3], std::stod(argv[4]));
  if (argc != 2) {
    std::fprintf(stderr, "usage: mpi_equivalence OUT.txt | --compare A B TOL | --has_mpi\n");
    return 2;
  }
  const Distributed& ranks = Distributed::World();
  torch::set_num_threads(1);
  torch::manual_seed(11);
  const int64_t rows = 64, no = 10, labels = 3, na = 4, ds = 6;
  // The fixed batch (the same on every rank), then this rank's share of the rows.
  torch::Tensor obs = torch::randn({rows, no}) * 3 + 1;
  torch::Tensor label = torch::randint(0, labels, {rows}, torch::kLong);
  torch::Tensor cond = torch::one_hot(label, labels).to(torch::kFloat);
  torch::Tensor actions = torch::randn({rows, na});
  torch::Tensor advantages = torch::randn({rows}), returns = torch::randn({rows});
  torch::Tensor real = torch::randn({rows, 2 * ds}), fake = torch::randn({rows, 2 * ds}) + 0.5;
  auto mismatch_generator = torch::make_generator<torch::CPUGeneratorImpl>(5);
  torch::Tensor mismatched = MismatchedLabels(label, labels, mismatch_generator);
  policy::ActorCritic model(no, labels, na, false, 8, std::vector<int64_t>{32, 32}, std::vector<int64_t>{16, 16});
  policy::Mlp discriminator(2 * ds + labels, std::vector<int64_t>{32, 32}, 1);
  torch::Tensor log_probs;
  {
    torch::NoGradGuard no_grad;
    log_probs = model->policy->LogProb(model->Mean(obs, cond), actions) + 0.05 * torch::randn({rows});
  }
  const int64_t share = rows / ranks.size(), begin = ranks.rank() * share;
  auto mine = [&](const torch::Tensor& t) { return t.slice(0, begin, begin + share); };

  policy::RunningNormalizer normalizer(no);
  UpdateNormalizer(&normalizer, mine(obs), ranks);
  PpoOptions options;
  options.epochs = 1;
  options.minibatch_size = rows;  // one minibatch of all rows: its mean gradient is order-free
  options.learning_rate = 1e-3;
  PpoLearner ppo(model, options, ranks);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(7);
  ppo.Update({normalizer.Normalize(mine(obs)), mine(cond), mine(actions), mine(log_probs), mine(advantages), mine(returns)},
             generator);

  torch::optim::Adam disc_optimizer(discriminator->parameters(), torch::optim::AdamOptions(1e-3));
  DiscriminatorLoss loss = ComputeDiscriminatorLoss(discriminator, mine(real), mine(cond), mine(fake), mine(cond),
                                                    mine(mismatched), Method::kCsi, DiscriminatorWeights::For(Method::kCsi));
  disc_optimizer.zero_grad();
  loss.total.backward();
  ranks.AverageGradients(discriminator->parameters());
  disc_optimizer.step();

  if (ranks.is_root()) {
    std::ofstream out(argv[1]);
    out.precision(9);
    std::vector<torch::Tensor> all = model->parameters();
    for (const auto& p : discriminator->parameters()) all.push_back(p);
    all.push_back(normalizer.mean);
    all.push_back(normalizer.var);
    for (const auto& t : all) {
      torch::Tensor flat = t.detach().flatten().to(torch::kDouble).contiguous();
      for (int64_t i = 0; i < flat.numel(); ++i) out << flat.data_ptr<double>()[i] << "\n";
    }
  }
  return 0;
}
