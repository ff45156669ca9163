// Training throughput for one robot (H1, BRUCE or AlienGo) with the paper's settings on this machine: env steps/s end to end
// and the breakdown (environments, inference, PPO update, discriminator update) from log.csv;
// and the PPO update's FLOP rate against a plain GEMM of the same width. Goals: >= 3k env
// steps/s; update >= 60 % of the GEMM rate.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <torch/torch.h>

#include "core/allocator.h"
#include "formats/artifact.h"
#include "features/features.h"
#include "rl/train.h"
#include "skills/label.h"

using namespace csi;

int main(int argc, char** argv) {
  core::RetainFreedMemory();  // as every tool does (RunTool)
  // train_bench [ROOT] [NUM_ENVS] [ROBOT]: 256 environments by default (under a minute); the
  // paper's 4096 take about two minutes and 3 GB. ROBOT: h1 (default, the demo clips), bruce
  // (the demo clips) or aliengo (the six gaits of check_aliengo, from ../shared/data).
  std::string root = argc > 1 ? argv[1] : ".";
  const int num_envs = argc > 2 ? std::atoi(argv[2]) : 256;
  const std::string robot_name = argc > 3 ? argv[3] : "h1";
  if (num_envs < 1) {
    std::fprintf(stderr, "train_bench: NUM_ENVS '%s' is not a positive count\n", argv[2]);
    return 2;
  }
  if (robot_name != "h1" && robot_name != "bruce" && robot_name != "aliengo") {
    std::fprintf(stderr, "train_bench: ROBOT '%s' is not h1, bruce or aliengo\n", robot_name.c_str());
    return 2;
  }
  std::filesystem::current_path(root);
  std::string dir = (std::filesystem::temp_directory_path() / "csi_train_bench").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  skills::Options label;
  label.manifest = "data/skills/demo_" + robot_name + ".yaml";
  if (robot_name == "aliengo") {
    label.manifest = "data/skills/check_aliengo.yaml";
    label.data_dir = std::filesystem::absolute("../shared/data").string();
    if (!std::filesystem::is_directory(label.data_dir + "/reference/amp_for_hardware_aliengo")) {
      std::printf("train_bench: skipped aliengo: ../shared/data/reference/amp_for_hardware_aliengo is absent\n");
      return 0;
    }
  }
  label.output = dir + "/dataset.npz";
  formats::Artifact dataset = skills::BuildDataset(label);
  formats::WriteArtifact(label.output, dataset);

  rl::TrainOptions options;
  options.dataset = label.output;
  options.run_dir = dir + "/run";
  options.iterations = 4;
  options.num_envs = num_envs;
  options.horizon = 32;
  options.threads = 2;
  options.checkpoint_every = 1000;
  rl::RunTraining(options);

  std::ifstream log(options.run_dir + "/log.csv");
  std::string header, line, last;
  std::getline(log, header);
  double t_env = 0, t_inf = 0, t_ppo = 0, t_disc = 0;
  int rows = 0;
  while (std::getline(log, line)) {
    last = line;
    std::vector<std::string> f;
    std::stringstream in(line);
    for (std::string x; std::getline(in, x, ',');) f.push_back(x);
    if (rows++ == 0) continue;  // the first iteration warms up
    t_env += std::stod(f[18]);
    t_inf += std::stod(f[19]);
    t_ppo += std::stod(f[20]);
    t_disc += std::stod(f[21]);
  }
  const int measured = rows - 1;
  const double steps = double(options.num_envs) * options.horizon * measured;
  const double total = t_env + t_inf + t_ppo + t_disc;
  std::printf("%s, %d envs x %d steps, %d threads, %d measured iterations\n", robot_name.c_str(), options.num_envs,
              options.horizon, options.threads, measured);
  std::printf("env steps/s %.0f (goal >= 3000)\n", steps / total);
  std::printf("breakdown: environments %.0f %%, inference %.0f %%, PPO update %.0f %%, discriminator %.0f %%\n",
              100 * t_env / total, 100 * t_inf / total, 100 * t_ppo / total, 100 * t_disc / total);

  // PPO FLOPs: forward + backward ~ 6 flops per weight per sample, policy and value MLPs.
  robot::Robot robot = robot::LoadRobot("data/robots/" + robot_name + "/" + robot_name + ".yaml", {}, false);
  const double in = features::ObservationSize(robot) + 8, na = robot.model.nq();
  const double weights = 2 * (in * 512 + 512 * 256) + 256 * na + 256;
  const double samples = double(options.num_envs) * options.horizon * options.epochs;
  const double update_flops = 6 * weights * samples;
  const double update_rate = update_flops / (t_ppo / measured);
  torch::set_num_threads(options.threads);
  // The reference GEMM has the update's shape: one minibatch through the 512 -> 256 layer.
  const int64_t gemm_rows = std::min<int64_t>(options.minibatch_size, int64_t(options.num_envs) * options.horizon);
  torch::Tensor a = torch::randn({gemm_rows, 512}), b = torch::randn({512, 256});
  torch::mm(a, b);
  auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 20; ++k) torch::mm(a, b);
  double gemm_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 20;
  double gemm_rate = 2.0 * gemm_rows * 512 * 256 / gemm_s;
  std::printf("PPO update %.1f GFLOP/s vs GEMM %.1f GFLOP/s: %.0f %% (goal >= 60 %%)\n", update_rate / 1e9,
              gemm_rate / 1e9, 100 * update_rate / gemm_rate);
  // The training state beside the last checkpoint (exact --resume): its replay rows are what
  // grows, to --replay_size (1e6 in the paper) transitions of two discriminator states each.
  const std::string state = options.run_dir + "/checkpoint_4.state.pt";
  const double replay_row_bytes = 2.0 * features::DiscriminatorStateSize(robot) * sizeof(float);
  std::printf("training state %.1f MB with %.0f replay rows; %.0f MB with a full replay buffer of 1e6\n",
              std::filesystem::file_size(state) / 1e6, steps / measured * 4,
              (std::filesystem::file_size(state) + (1e6 - steps / measured * 4) * replay_row_bytes) / 1e6);
  std::filesystem::remove_all(dir);
  return 0;
}
