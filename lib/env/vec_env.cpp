#include "env/vec_env.h"

#include "core/error.h"

namespace csi::env {

VecEnv::VecEnv(const robot::Robot& robot, const features::ReferenceMotions* references, int num_labels, int num_envs, int threads,
               const EnvOptions& options, uint64_t seed)
    : pool_(threads), nq_(robot.model.nq()), no_(features::ObservationSize(robot, options.policy_linear_velocity)), ds_(features::DiscriminatorStateSize(robot)) {
  std::seed_seq sequence{seed};
  std::vector<uint64_t> seeds(num_envs);
  std::vector<uint32_t> words(2 * num_envs);
  sequence.generate(words.begin(), words.end());
  for (int i = 0; i < num_envs; ++i) seeds[i] = (uint64_t(words[2 * i]) << 32) | words[2 * i + 1];
  envs_.resize(num_envs);
  // Build the worlds on the pool too: each env owns its Bullet world.
  pool_.ParallelFor(num_envs, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) envs_[i] = std::make_unique<Env>(robot, references, num_labels, options, seeds[i]);
  });
  observations_.resize(static_cast<size_t>(num_envs) * no_);
  states_.resize(static_cast<size_t>(num_envs) * ds_);
  next_states_.resize(static_cast<size_t>(num_envs) * ds_);
  next_observations_.resize(static_cast<size_t>(num_envs) * no_);
  regularizers_.resize(static_cast<size_t>(num_envs) * 4);
  tracking_.resize(num_envs);
  labels_.resize(num_envs);
  terminated_.assign(num_envs, 0);
  timed_out_.assign(num_envs, 0);
  ended_episode_steps_.assign(num_envs, 0);
  ended_episode_starts_.assign(num_envs, {-1, 0});
  blown_.assign(num_envs, 0);
  for (int i = 0; i < num_envs; ++i) Write(i);
}

void VecEnv::Write(int i) {
  envs_[i]->Observation(&observations_[static_cast<size_t>(i) * no_]);
  envs_[i]->DiscState(&states_[static_cast<size_t>(i) * ds_]);
  labels_[i] = envs_[i]->label();
}

void VecEnv::EndEpisode(int i) {
  ended_episode_steps_[i] = envs_[i]->steps();
  ended_episode_starts_[i] = {envs_[i]->start_frame(), envs_[i]->start_label()};
  envs_[i]->Reset();
}

void VecEnv::ResetAll() {
  pool_.ParallelFor(num_envs(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      envs_[i]->Reset();
      Write(i);
    }
  });
}

void VecEnv::StaggerTimeLimits() {
  for (auto& env : envs_) env->RandomizeElapsedSteps();
}

std::vector<EnvSnapshot> VecEnv::Snapshot() const {
  std::vector<EnvSnapshot> snapshots;
  for (const auto& env : envs_) snapshots.push_back(env->Snapshot());
  return snapshots;
}

void VecEnv::Restore(const std::vector<EnvSnapshot>& snapshots) {
  if (snapshots.size() != envs_.size()) {
    throw core::FormatError(std::to_string(snapshots.size()) + " environment snapshots for " +
                                std::to_string(envs_.size()) + " environments",
                            "resume with the --num_envs (and rank count) the run had");
  }
  // Checked first: the pool's workers must not throw.
  for (int i = 0; i < num_envs(); ++i) envs_[i]->CheckSnapshot(snapshots[i]);
  pool_.ParallelFor(num_envs(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      envs_[i]->Restore(snapshots[i]);
      Write(i);
    }
  });
}

void VecEnv::SetLabels(const std::vector<int>& labels) {
  for (int i = 0; i < num_envs(); ++i) {
    envs_[i]->set_label(labels[i]);
    labels_[i] = labels[i];
  }
}

void VecEnv::SetLabelWeights(const std::vector<double>& weights) {
  for (auto& env : envs_) env->set_label_weights(weights);
}

void VecEnv::Terminate(int i) {
  if (terminated_[i] || timed_out_[i]) return;  // it ended already
  terminated_[i] = 1;
  EndEpisode(i);
  Write(i);
}

void VecEnv::Step(const float* actions) {
  pool_.ParallelFor(num_envs(), [&](int begin, int end) {
    Eigen::VectorXd action(nq_);
    for (int i = begin; i < end; ++i) {
      for (int k = 0; k < nq_; ++k) action[k] = actions[static_cast<size_t>(i) * nq_ + k];
      StepResult r = envs_[i]->Step(action);
      envs_[i]->DiscState(&next_states_[static_cast<size_t>(i) * ds_]);
      envs_[i]->Observation(&next_observations_[static_cast<size_t>(i) * no_]);
      float* reg = &regularizers_[static_cast<size_t>(i) * 4];
      reg[0] = static_cast<float>(r.joint_velocity_change);
      reg[1] = static_cast<float>(r.energy);
      reg[2] = static_cast<float>(r.action_rate);
      reg[3] = static_cast<float>(r.torque);
      tracking_[i] = static_cast<float>(r.tracking);
      terminated_[i] = r.terminated;
      timed_out_[i] = r.timed_out;
      blown_[i] = r.blew_up;
      if (r.terminated || r.timed_out) {
        EndEpisode(i);
      } else {
        ended_episode_steps_[i] = 0;
      }
      Write(i);
    }
  });
  for (uint8_t b : blown_) blow_ups_ += b;
}

}  // namespace csi::env
