// Evaluation speed: motion matching of 2000 x 200 trajectory transitions against 10k reference
// transitions, and APD over 2000 trajectories of 200 steps, with H1's state size (66 features,
// 132 per transition). Goals: each < 10 s on 2 cores.
#include <chrono>
#include <vector>
#include <cstdio>
#include <random>

#include "eval/evaluate.h"
#include "eval/matching.h"

using namespace csi;

int main() {
  const int ds = 66, trajectories = 2000, steps = 200, references = 10000;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise;
  eval::Matrix queries(static_cast<Eigen::Index>(trajectories) * (steps - 1), 2 * ds), refs(references, 2 * ds);
  for (Eigen::Index i = 0; i < queries.size(); ++i) queries.data()[i] = noise(rng);
  for (Eigen::Index i = 0; i < refs.size(); ++i) refs.data()[i] = noise(rng);
  auto start = std::chrono::steady_clock::now();
  std::vector<int> nearest = eval::NearestRows(queries, refs);
  double match_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("matching %ld transitions x %d references: %.2f s (goal < 10 s)%s\n", static_cast<long>(queries.rows()),
              references, match_s, match_s < 10 ? "" : "  NOT met");

  std::vector<float> states(static_cast<size_t>(trajectories) * steps * ds);
  for (float& x : states) x = noise(rng);
  formats::Artifact t("trajectories");
  t.meta() = {{"robot", "h1"}, {"fps", 50}, {"label_names", {"a"}}};
  t.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", ds}}};
  t.Set("states", formats::Array::From<float>({trajectories, steps, ds}, states));
  t.Set("labels", formats::Array::From<int32_t>({trajectories, steps}, std::vector<int32_t>(trajectories * steps, 0)));
  t.Set("terminated", formats::Array::From<bool>({trajectories, steps}, std::vector<bool>(trajectories * steps, false)));
  t.Set("seeds", formats::Array::From<uint64_t>({trajectories}, std::vector<uint64_t>(trajectories, 1)));
  const std::vector<formats::Artifact> files = {t};  // one rollout: 10 random subsets of it
  start = std::chrono::steady_clock::now();
  eval::ApdMetrics(files, 10, 0, 1);
  double apd_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("APD of %d trajectories x %d steps, 10 samplings: %.2f s (goal < 10 s)%s\n", trajectories, steps, apd_s,
              apd_s < 10 ? "" : "  NOT met");
  return 0;
}
