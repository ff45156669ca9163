// Tokenizers of the NLI models' own files, so a TorchScript export needs no Python at run time:
// byte-level BPE (vocab.json + merges.txt: BART, RoBERTa, GPT-2) and WordPiece (vocab.txt:
// BERT-style). Both encode a premise/hypothesis pair the way their models were trained.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace csi::language {

struct Encoding {
  std::vector<int64_t> ids;
  std::vector<int64_t> type_ids;  // segment of each token (0 premise, 1 hypothesis; all 0 for BPE models)
};

class Tokenizer {
 public:
  virtual ~Tokenizer() = default;
  // Token ids of `text` without special tokens.
  virtual std::vector<int64_t> Encode(const std::string& text) const = 0;
  // The model's pair format with its special tokens.
  virtual Encoding EncodePair(const std::string& premise, const std::string& hypothesis) const = 0;
  virtual int64_t pad_id() const = 0;
  virtual bool uses_type_ids() const = 0;
};

// GPT-2's byte-level BPE. Pre-tokenisation follows GPT-2's pattern ('s 't 're 've 'm 'll 'd,
// ?letters, ?digits, ?other, spaces); bytes >= 0x80 count as letters (exact for accented Latin
// words, an approximation for non-letter Unicode symbols). Pairs: <s> A </s></s> B </s>.
class ByteLevelBpeTokenizer : public Tokenizer {
 public:
  ByteLevelBpeTokenizer(const std::string& vocab_json, const std::string& merges_txt);
  std::vector<int64_t> Encode(const std::string& text) const override;
  Encoding EncodePair(const std::string& premise, const std::string& hypothesis) const override;
  int64_t pad_id() const override { return pad_; }
  bool uses_type_ids() const override { return false; }
  // The BPE pieces of one pre-tokenised word (already byte-mapped), for tests.
  std::vector<std::string> Bpe(const std::string& mapped_word) const;

 private:
  int64_t Id(const std::string& token) const;
  std::unordered_map<std::string, int64_t> vocab_;
  std::map<std::pair<std::string, std::string>, int> ranks_;
  std::string byte_to_unicode_[256];
  int64_t bos_ = 0, eos_ = 2, pad_ = 1, unk_ = 3;
  mutable std::unordered_map<std::string, std::vector<std::string>> cache_;
};

// BERT's WordPiece: lower-casing (optional), whitespace and punctuation splitting, greedy
// longest-match with "##" continuations, [UNK] for words it cannot split.
// Pairs: [CLS] A [SEP] B [SEP] with type ids 0 ... 0 1 ... 1.
class WordPieceTokenizer : public Tokenizer {
 public:
  WordPieceTokenizer(const std::string& vocab_txt, bool lower_case = true);
  std::vector<int64_t> Encode(const std::string& text) const override;
  Encoding EncodePair(const std::string& premise, const std::string& hypothesis) const override;
  int64_t pad_id() const override { return pad_; }
  bool uses_type_ids() const override { return true; }

 private:
  int64_t Id(const std::string& token) const;
  std::unordered_map<std::string, int64_t> vocab_;
  bool lower_case_;
  int64_t cls_ = 0, sep_ = 0, pad_ = 0, unk_ = 0;
};

// The tokenizer whose files lie in `dir`: vocab.json + merges.txt, else vocab.txt.
std::unique_ptr<Tokenizer> LoadTokenizer(const std::string& dir, bool lower_case = true);

}  // namespace csi::language
