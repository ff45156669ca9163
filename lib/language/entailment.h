// Zero-shot entailment backends: how strongly a premise (the user's command) entails each
// hypothesis (a skill caption). Scores lie in [0, 1]; 1 = entailed.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace csi::language {

class EntailmentScorer {
 public:
  virtual ~EntailmentScorer() = default;
  // One score per hypothesis. The hypotheses are the whole candidate set, so a backend may use
  // it (the lexical one weighs words by how few candidates share them).
  virtual std::vector<double> Score(const std::string& premise, const std::vector<std::string>& hypotheses) = 0;
  virtual std::string name() const = 0;
};

}  // namespace csi::language
