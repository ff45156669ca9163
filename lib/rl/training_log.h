// csi-train's log.csv: one row per iteration, filled by name. The columns are one list of
// (name, decimals, field), so the header and the rows cannot drift apart, and a new term is one
// field and one line of that list. Columns are only ever appended: an older run's header must
// stay a prefix of this one when it is resumed (rl/training_eval.h TruncateRunCsv pads its rows).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/csv_table.h"

namespace csi::rl {

// What one iteration measured. Rewards and D are batch means; D is the sigmoid of the logit
// (CAMP's least-squares D as it is); seconds are this iteration's, by phase.
struct IterationRecord {
  double iteration = 0, env_steps = 0, steps_per_s = 0;
  double reward_style = 0, reward_joint_velocity = 0, reward_energy = 0, reward_action_rate = 0, reward_torque = 0;
  double episode_length = 0;
  double d_real = 0, d_fake = 0, d_mismatched = 0;
  double loss_imitation = 0, loss_condition_aware = 0, loss_weight_decay = 0, loss_gradient_penalty = 0;
  double policy_loss = 0, value_loss = 0;
  double seconds_env = 0, seconds_inference = 0, seconds_ppo = 0, seconds_discriminator = 0, seconds_allreduce = 0;
  double penalty_scale = 0, reward_skill_velocity = 0, w_skill_velocity = 0, approx_kl = 0, learning_rate = 0;
  std::vector<double> d_policy_skill;  // mean D on the policy's windows, per commanded skill
  double action_std = 0;               // the policy's mean exploration standard deviation
  double reward_tracking = 0, w_tracking = 0;
};

// log.csv's episode length: the mean true length of the last `capacity` episodes that ended
// (rsl_rl's window of 100). An iteration's steps / episodes read as the horizon in iterations
// where none ended and swung between the horizon and n x horizon when the environments timed
// out together (a run resumed approximately, before StaggerTimeLimits).
class RecentEpisodes {
 public:
  explicit RecentEpisodes(size_t capacity = 100) : capacity_(capacity) {}
  void Add(int steps);
  bool empty() const { return lengths_.empty(); }
  double Mean() const;  // 0 when empty

 private:
  size_t capacity_;
  std::deque<int> lengths_;
  long sum_ = 0;
};

class TrainingLog {
 public:
  explicit TrainingLog(int64_t labels);
  std::string Header() const { return table_.Header(); }  // no newline
  // No newline; std::logic_error unless d_policy_skill holds one value per label.
  std::string Row(const IterationRecord& record) const;

 private:
  int64_t labels_;
  core::CsvTable table_;
};

}  // namespace csi::rl
