// The transformer entailment backend: a TorchScript sequence-classification NLI model (e.g.
// bart-large-mnli exported as the README shows) and its tokenizer files in one directory:
//   model.pt                   torch.jit.trace/script of model(input_ids, attention_mask) -> logits [B, classes]
//   vocab.json + merges.txt    (BART, RoBERTa) or vocab.txt (BERT-style; token_type_ids passed third)
//   config.json (optional)     its "id2label" names the entailment and contradiction classes;
//                              without it bart-large-mnli's order: 0 contradiction, 1 neutral, 2 entailment;
//                              "csi_trace_shape": [batch, length] pads every call to the shape a
//                              traced model was traced with (Hugging Face traces are shape-bound)
// A hypothesis' score is P(entailment) against contradiction alone, as zero-shot classification
// does for independent candidates.
#pragma once

#include <memory>
#include <string>

#include <torch/script.h>

#include "language/entailment.h"
#include "language/tokenizer.h"

namespace csi::language {

class NliEntailment : public EntailmentScorer {
 public:
  explicit NliEntailment(const std::string& model_dir, const std::string& device = "cpu", int batch = 16);

  std::vector<double> Score(const std::string& premise, const std::vector<std::string>& hypotheses) override;
  std::string name() const override { return "nli-torchscript"; }
  // Raw logits [hypotheses, classes], for tests.
  torch::Tensor Logits(const std::string& premise, const std::vector<std::string>& hypotheses);
  int entailment_index() const { return entailment_; }
  int contradiction_index() const { return contradiction_; }

 private:
  torch::jit::script::Module module_;
  std::unique_ptr<Tokenizer> tokenizer_;
  torch::Device device_;
  int batch_;
  int entailment_ = 2, contradiction_ = 0;
  int64_t max_length_ = 1024;
  int64_t fixed_width_ = 0;  // > 0: every batch padded to [batch_, fixed_width_]
};

}  // namespace csi::language
