#include "rl/discriminator_learner.h"

#include <utility>

namespace csi::rl {

namespace {

std::vector<torch::Tensor> LearnedParameters(policy::Mlp& discriminator, policy::MotionEncoder& encoder) {
  std::vector<torch::Tensor> parameters = discriminator->parameters();
  if (encoder) {  // the encoder learns through the discriminator's loss
    for (const auto& p : encoder->parameters()) parameters.push_back(p);
  }
  return parameters;
}

}  // namespace

DiscriminatorLearner::DiscriminatorLearner(policy::Mlp discriminator, policy::MotionEncoder encoder, const policy::ReferenceWindows* windows,
                                           ReferenceTransitions reference, const DiscriminatorLearnerOptions& options,
                                           const Distributed& ranks)
    : discriminator_(std::move(discriminator)),
      encoder_(std::move(encoder)),
      windows_(windows),
      reference_(std::move(reference)),
      options_(options),
      ranks_(ranks),
      parameters_(LearnedParameters(discriminator_, encoder_)),
      optimizer_(parameters_, torch::optim::AdamOptions(options.learning_rate)) {}

DiscriminatorLoss DiscriminatorLearner::Update(const Replay& replay, const policy::RunningNormalizer& states,
                                               torch::Generator& generator,
                                               const std::function<void(const torch::Tensor&)>& check_total) {
  const bool calm = options_.method == Method::kCalm;
  const int64_t batch = options_.batch, width = options_.window_width;
  auto one_hot = [&](const torch::Tensor& l) { return policy::LabelConditions(l, options_.labels); };
  DiscriminatorLoss last;
  for (int k = 0; k < options_.updates; ++k) {
    torch::Tensor ri = torch::randint(0, reference_.windows.size(0), {batch}, generator, torch::kLong);
    torch::Tensor fi = torch::randint(0, replay.size, {batch}, generator, torch::kLong);
    torch::Tensor rl = reference_.labels.index_select(0, ri);
    torch::Tensor fake = replay.data.index_select(0, fi);
    torch::Tensor real_cond, fake_cond, encoder_loss;
    if (calm) {
      // Real windows are conditioned on the latent of the encoder window ending at their s_t+1.
      torch::Tensor ends = reference_.frames.index_select(0, ri) + 1;
      real_cond = encoder_->forward(windows_->Windows(ends, states));
      torch::Tensor shifts = torch::randint(1, options_.calm.window / 2, {batch}, generator, torch::kLong);
      torch::Tensor overlap = encoder_->forward(windows_->Windows(windows_->Shifted(ends, shifts), states));
      std::vector<int64_t> clip_ids(batch);
      const int64_t* end = ends.data_ptr<int64_t>();  // a fresh contiguous tensor
      for (int64_t b = 0; b < batch; ++b) clip_ids[b] = windows_->clip_of(end[b]);
      encoder_loss = EncoderRegularization(real_cond, overlap, torch::tensor(clip_ids, torch::kLong));
      fake_cond = fake.slice(1, width);
    } else {
      real_cond = one_hot(rl);
      fake_cond = one_hot(replay.labels.index_select(0, fi));
    }
    last = ComputeDiscriminatorLoss(discriminator_, NormalizeWindows(reference_.windows.index_select(0, ri), states),
                                    real_cond, NormalizeWindows(fake.slice(1, 0, width), states), fake_cond,
                                    calm ? torch::Tensor() : MismatchedLabels(rl, options_.labels, generator),
                                    options_.method, options_.weights);
    torch::Tensor total = calm ? last.total + options_.calm.encoder_coefficient * encoder_loss : last.total;
    check_total(total.detach());
    optimizer_.zero_grad();
    total.backward();
    ranks_.AverageGradients(parameters_);
    optimizer_.step();
  }
  return last;
}

}  // namespace csi::rl
