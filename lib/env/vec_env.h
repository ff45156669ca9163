// N environments stepped on a thread pool with contiguous float buffers in and out and one RNG
// stream per environment (the same seed gives the same trajectories, whatever the threads).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/thread_pool.h"
#include "env/env.h"

namespace csi::env {

class VecEnv {
 public:
  VecEnv(const robot::Robot& robot, const features::ReferenceMotions* references, int num_labels, int num_envs, int threads,
         const EnvOptions& options, uint64_t seed);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int action_size() const { return nq_; }
  int observation_size() const { return no_; }
  int state_size() const { return ds_; }

  // actions: num_envs x nq. Afterwards: next_states holds s_(t+1) of every env before any reset
  // (the transition's second state), the flags say which ended, and observations / states /
  // labels describe the envs after auto-reset (what the next action is chosen from).
  void Step(const float* actions);
  void ResetAll();
  // Ends env i's episode as a fall after the last Step (terminated, its length recorded) and
  // starts the next: an early termination the trainer decides (a low style reward).
  void Terminate(int i);
  // Env::RandomizeElapsedSteps in every environment (a run resumed without its environments).
  void StaggerTimeLimits();
  // Commands skill labels[i] in env i (observations follow at the next Step).
  void SetLabels(const std::vector<int>& labels);
  // The skill probabilities of every later episode start (empty: uniform).
  void SetLabelWeights(const std::vector<double>& weights);

  // Every environment's snapshot, and the continuation from them (worlds rebuilt, in parallel).
  std::vector<EnvSnapshot> Snapshot() const;
  void Restore(const std::vector<EnvSnapshot>& snapshots);

  const std::vector<float>& observations() const { return observations_; }  // num_envs x no
  const std::vector<float>& states() const { return states_; }              // num_envs x ds
  const std::vector<float>& next_states() const { return next_states_; }    // num_envs x ds
  // Observations before any reset (to bootstrap the value of timed-out episodes).
  const std::vector<float>& next_observations() const { return next_observations_; }
  // Per env: the four regularisers of the last step (StepResult order).
  const std::vector<float>& regularizers() const { return regularizers_; }  // num_envs x 4
  // Per env: the last step's StepResult::tracking.
  const std::vector<float>& tracking() const { return tracking_; }
  const std::vector<int>& labels() const { return labels_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  const std::vector<uint8_t>& timed_out() const { return timed_out_; }
  // Per env: the steps of the episode that ended at the last step (0: it goes on).
  const std::vector<int>& ended_episode_steps() const { return ended_episode_steps_; }
  // Per env: where the episode that ended at the last step started, (Env::start_frame,
  // Env::start_label); meaningful only where ended_episode_steps is non-zero.
  const std::vector<std::pair<int, int>>& ended_episode_starts() const { return ended_episode_starts_; }
  long blow_ups() const { return blow_ups_; }
  void set_blow_ups(long count) { blow_ups_ = count; }
  Env& env(int i) { return *envs_[i]; }

 private:
  void Write(int i);
  // Records env i's ended episode (length, start) and resets it (Write follows).
  void EndEpisode(int i);
  std::vector<std::unique_ptr<Env>> envs_;
  core::ThreadPool pool_;
  int nq_, no_, ds_;
  std::vector<float> observations_, states_, next_states_, next_observations_, regularizers_, tracking_;
  std::vector<int> labels_, ended_episode_steps_;
  std::vector<std::pair<int, int>> ended_episode_starts_;
  std::vector<uint8_t> terminated_, timed_out_, blown_;
  long blow_ups_ = 0;
};

}  // namespace csi::env
