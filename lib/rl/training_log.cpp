#include "rl/training_log.h"

#include <stdexcept>

namespace csi::rl {

void RecentEpisodes::Add(int steps) {
  lengths_.push_back(steps);
  sum_ += steps;
  if (lengths_.size() > capacity_) {
    sum_ -= lengths_.front();
    lengths_.pop_front();
  }
}

double RecentEpisodes::Mean() const { return lengths_.empty() ? 0.0 : double(sum_) / lengths_.size(); }

namespace {

struct Column {
  const char* name;
  int decimals;
  double IterationRecord::*field;
};

// Before the per-skill columns.
constexpr Column kHead[] = {
    {"iteration", 0, &IterationRecord::iteration},
    {"env_steps", 0, &IterationRecord::env_steps},
    {"steps_per_s", 1, &IterationRecord::steps_per_s},
    {"reward_style", 5, &IterationRecord::reward_style},
    {"reward_joint_velocity", 5, &IterationRecord::reward_joint_velocity},
    {"reward_energy", 5, &IterationRecord::reward_energy},
    {"reward_action_rate", 5, &IterationRecord::reward_action_rate},
    {"reward_torque", 5, &IterationRecord::reward_torque},
    {"episode_length", 2, &IterationRecord::episode_length},
    {"d_real", 4, &IterationRecord::d_real},
    {"d_fake", 4, &IterationRecord::d_fake},
    {"d_mismatched", 4, &IterationRecord::d_mismatched},
    {"loss_imitation", 5, &IterationRecord::loss_imitation},
    {"loss_condition_aware", 5, &IterationRecord::loss_condition_aware},
    {"loss_weight_decay", 5, &IterationRecord::loss_weight_decay},
    {"loss_gradient_penalty", 5, &IterationRecord::loss_gradient_penalty},
    {"policy_loss", 5, &IterationRecord::policy_loss},
    {"value_loss", 5, &IterationRecord::value_loss},
    {"seconds_env", 6, &IterationRecord::seconds_env},
    {"seconds_inference", 6, &IterationRecord::seconds_inference},
    {"seconds_ppo", 6, &IterationRecord::seconds_ppo},
    {"seconds_discriminator", 6, &IterationRecord::seconds_discriminator},
    {"seconds_allreduce", 6, &IterationRecord::seconds_allreduce},
    {"penalty_scale", 6, &IterationRecord::penalty_scale},
    {"reward_skill_velocity", 6, &IterationRecord::reward_skill_velocity},
    {"w_skill_velocity", 6, &IterationRecord::w_skill_velocity},
    {"approx_kl", 6, &IterationRecord::approx_kl},
    {"learning_rate", 6, &IterationRecord::learning_rate},
};
// After them (appended later, hence after).
constexpr Column kTail[] = {
    {"action_std", 6, &IterationRecord::action_std},
    {"reward_tracking", 6, &IterationRecord::reward_tracking},
    {"w_tracking", 6, &IterationRecord::w_tracking},
};

}  // namespace

TrainingLog::TrainingLog(int64_t labels) : labels_(labels) {
  for (const Column& c : kHead) table_.Add(c.name, c.decimals);
  for (int64_t l = 0; l < labels; ++l) table_.Add("d_policy_skill_" + std::to_string(l));
  for (const Column& c : kTail) table_.Add(c.name, c.decimals);
}

std::string TrainingLog::Row(const IterationRecord& record) const {
  if (static_cast<int64_t>(record.d_policy_skill.size()) != labels_) {
    throw std::logic_error("TrainingLog::Row: " + std::to_string(record.d_policy_skill.size()) +
                           " per-skill values for " + std::to_string(labels_) + " labels");
  }
  std::vector<double> values;
  for (const Column& c : kHead) values.push_back(record.*c.field);
  values.insert(values.end(), record.d_policy_skill.begin(), record.d_policy_skill.end());
  for (const Column& c : kTail) values.push_back(record.*c.field);
  return table_.Row(values);
}

}  // namespace csi::rl
