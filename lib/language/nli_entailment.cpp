#include "language/nli_entailment.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"

namespace csi::language {

NliEntailment::NliEntailment(const std::string& model_dir, const std::string& device, int batch)
    : device_(device), batch_(std::max(1, batch)) {
  const std::string model = model_dir + "/model.pt";
  if (!core::FileExists(model)) {
    throw core::InputError("NLI model '" + model + "' not found", "export one with the commands in docs/tools/csi-command.md (Language models)");
  }
  try {
    module_ = torch::jit::load(model, device_);
  } catch (const c10::Error& e) {
    throw core::FormatError(model + ": not a TorchScript module (" + std::string(e.what_without_backtrace()).substr(0, 200) + ")");
  }
  module_.eval();
  tokenizer_ = LoadTokenizer(model_dir);
  const std::string config = model_dir + "/config.json";
  if (core::FileExists(config)) {
    const nlohmann::json c = core::ParseJson(core::ReadFile(config), config);
    if (c.contains("max_position_embeddings")) max_length_ = c["max_position_embeddings"].get<int64_t>();
    // A traced model may only take the input shape it was traced with: pad every batch to it.
    if (c.contains("csi_trace_shape")) {
      const auto& shape = c["csi_trace_shape"];
      if (!shape.is_array() || shape.size() != 2 || shape[0].get<int64_t>() < 1 || shape[1].get<int64_t>() < 4) {
        throw core::FormatError(config + ": csi_trace_shape must be [batch, sequence length]");
      }
      batch_ = static_cast<int>(shape[0].get<int64_t>());
      max_length_ = fixed_width_ = shape[1].get<int64_t>();
    }
    if (c.contains("id2label")) {
      entailment_ = contradiction_ = -1;
      for (const auto& [id, label] : c["id2label"].items()) {
        std::string name = label.get<std::string>();
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
        if (name.rfind("entail", 0) == 0) entailment_ = std::stoi(id);
        if (name.rfind("contradict", 0) == 0) contradiction_ = std::stoi(id);
      }
      if (entailment_ < 0 || contradiction_ < 0) {
        throw core::FormatError(config + ": id2label names no entailment and contradiction classes",
                                "is this an NLI (MNLI-style) model?");
      }
    }
  }
}

torch::Tensor NliEntailment::Logits(const std::string& premise, const std::vector<std::string>& hypotheses) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> out;
  for (size_t begin = 0; begin < hypotheses.size(); begin += batch_) {
    const size_t end = std::min(hypotheses.size(), begin + batch_);
    std::vector<Encoding> pairs;
    int64_t width = 0;
    for (size_t h = begin; h < end; ++h) {
      pairs.push_back(tokenizer_->EncodePair(premise, hypotheses[h]));
      if (static_cast<int64_t>(pairs.back().ids.size()) > max_length_) {
        throw core::UsageError("command and caption are " + std::to_string(pairs.back().ids.size()) +
                               " tokens, the model takes " + std::to_string(max_length_));
      }
      width = std::max<int64_t>(width, pairs.back().ids.size());
    }
    const int64_t count = static_cast<int64_t>(pairs.size());
    if (fixed_width_ > 0) {
      width = fixed_width_;
      while (static_cast<int>(pairs.size()) < batch_) pairs.push_back(pairs.front());  // filler rows, dropped below
    }
    const int64_t rows = static_cast<int64_t>(pairs.size());
    torch::Tensor ids = torch::full({rows, width}, tokenizer_->pad_id(), torch::kLong);
    torch::Tensor mask = torch::zeros({rows, width}, torch::kLong);
    torch::Tensor types = torch::zeros({rows, width}, torch::kLong);
    for (int64_t r = 0; r < rows; ++r) {
      const int64_t n = static_cast<int64_t>(pairs[r].ids.size());
      ids[r].slice(0, 0, n).copy_(torch::tensor(pairs[r].ids, torch::kLong));
      types[r].slice(0, 0, n).copy_(torch::tensor(pairs[r].type_ids, torch::kLong));
      mask[r].slice(0, 0, n).fill_(1);
    }
    std::vector<torch::jit::IValue> inputs = {ids.to(device_), mask.to(device_)};
    if (tokenizer_->uses_type_ids()) inputs.push_back(types.to(device_));
    torch::jit::IValue result = module_.forward(inputs);
    // Traced Hugging Face models return a tensor, a tuple (logits first) or a dict with "logits".
    torch::Tensor logits;
    if (result.isTensor()) logits = result.toTensor();
    else if (result.isTuple()) logits = result.toTuple()->elements().at(0).toTensor();
    else if (result.isGenericDict()) logits = result.toGenericDict().at("logits").toTensor();
    else throw core::FormatError("the NLI model returned neither logits, a tuple nor a dict");
    if (logits.dim() != 2 || logits.size(0) != rows || logits.size(1) <= std::max(entailment_, contradiction_)) {
      throw core::FormatError("the NLI model returned logits of shape " + std::to_string(logits.dim()) +
                              "-D, expected [pairs, classes] with classes > " + std::to_string(std::max(entailment_, contradiction_)));
    }
    out.push_back(logits.slice(0, 0, count).to(torch::kCPU).to(torch::kFloat));
  }
  return out.empty() ? torch::zeros({0, 3}) : torch::cat(out);
}

std::vector<double> NliEntailment::Score(const std::string& premise, const std::vector<std::string>& hypotheses) {
  torch::Tensor logits = Logits(premise, hypotheses);
  std::vector<double> scores;
  for (int64_t h = 0; h < logits.size(0); ++h) {
    torch::Tensor pair = torch::stack({logits[h][contradiction_], logits[h][entailment_]});
    scores.push_back(torch::softmax(pair, 0)[1].item<double>());
  }
  return scores;
}

}  // namespace csi::language
