#include "language/tokenizer.h"

#include <cctype>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"

namespace csi::language {
namespace {

std::string Utf8(uint32_t cp) {
  std::string s;
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xc0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    s += static_cast<char>(0xe0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    s += static_cast<char>(0x80 | (cp & 0x3f));
  }
  return s;
}

// UTF-8 characters of s (each a byte string).
std::vector<std::string> Characters(const std::string& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
    out.push_back(s.substr(i, n));
    i += n;
  }
  return out;
}

bool IsLetter(unsigned char c) { return std::isalpha(c) || c >= 0x80; }
bool IsDigit(unsigned char c) { return std::isdigit(c); }
bool IsSpace(unsigned char c) { return std::isspace(c); }

// GPT-2's pre-tokenisation pattern over bytes.
std::vector<std::string> PreTokenize(const std::string& text) {
  std::vector<std::string> out;
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    if (text[i] == '\'') {
      bool matched = false;
      for (const char* c : {"s", "t", "re", "ve", "m", "ll", "d"}) {
        const size_t len = std::char_traits<char>::length(c);
        if (text.compare(i + 1, len, c) == 0) {
          out.push_back(text.substr(i, len + 1));
          i += len + 1;
          matched = true;
          break;
        }
      }
      if (matched) continue;
    }
    size_t start = i;
    size_t j = i;
    if (text[j] == ' ' && j + 1 < n && !IsSpace(text[j + 1])) ++j;  // an optional leading space
    const unsigned char c = text[j];
    if (IsLetter(c)) {
      while (j < n && IsLetter(text[j])) ++j;
    } else if (IsDigit(c)) {
      while (j < n && IsDigit(text[j])) ++j;
    } else if (!IsSpace(c)) {
      while (j < n && !IsSpace(text[j]) && !IsLetter(text[j]) && !IsDigit(text[j])) ++j;
    } else {
      // \s+(?!\S): a run of spaces, leaving the last one to the next word; else all of them.
      while (j < n && IsSpace(text[j])) ++j;
      if (j < n && j - start > 1) --j;
    }
    out.push_back(text.substr(start, j - start));
    i = j;
  }
  return out;
}

}  // namespace

ByteLevelBpeTokenizer::ByteLevelBpeTokenizer(const std::string& vocab_json, const std::string& merges_txt) {
  for (const std::string& f : {vocab_json, merges_txt}) {
    if (!core::FileExists(f)) throw core::InputError("tokenizer file '" + f + "' not found", "export the model's tokenizer files beside it");
  }
  const nlohmann::json vocab = core::ParseJson(core::ReadFile(vocab_json), vocab_json);
  if (!vocab.is_object() || vocab.empty()) throw core::FormatError(vocab_json + ": expected an object token -> id");
  for (const auto& [token, id] : vocab.items()) {
    if (!id.is_number_integer()) {
      throw core::FormatError(vocab_json + ": token '" + token + "' has id " + id.dump().substr(0, 40) + ", expected an integer");
    }
    vocab_[token] = id.get<int64_t>();
  }
  std::istringstream merges(core::ReadFile(merges_txt));
  std::string line;
  int rank = 0;
  while (std::getline(merges, line)) {
    if (line.empty() || line.rfind("#version", 0) == 0) continue;
    const size_t space = line.find(' ');
    if (space == std::string::npos) throw core::FormatError(merges_txt + ": line '" + line + "' is not 'left right'");
    ranks_[{line.substr(0, space), line.substr(space + 1)}] = rank++;
  }
  // GPT-2's reversible byte -> printable code point map.
  int extra = 0;
  for (int b = 0; b < 256; ++b) {
    const bool printable = (b >= 33 && b <= 126) || (b >= 161 && b <= 172) || (b >= 174 && b <= 255);
    byte_to_unicode_[b] = Utf8(printable ? b : 256 + extra++);
  }
  auto special = [&](const char* token, int64_t fallback) {
    auto it = vocab_.find(token);
    return it != vocab_.end() ? it->second : fallback;
  };
  bos_ = special("<s>", 0);
  pad_ = special("<pad>", 1);
  eos_ = special("</s>", 2);
  unk_ = special("<unk>", 3);
}

std::vector<std::string> ByteLevelBpeTokenizer::Bpe(const std::string& mapped) const {
  auto cached = cache_.find(mapped);
  if (cached != cache_.end()) return cached->second;
  std::vector<std::string> parts = Characters(mapped);
  while (parts.size() > 1) {
    int best = -1;
    size_t at = 0;
    for (size_t k = 0; k + 1 < parts.size(); ++k) {
      auto it = ranks_.find({parts[k], parts[k + 1]});
      if (it != ranks_.end() && (best < 0 || it->second < best)) {
        best = it->second;
        at = k;
      }
    }
    if (best < 0) break;
    const std::string left = parts[at], right = parts[at + 1];
    std::vector<std::string> merged;
    for (size_t k = 0; k < parts.size(); ++k) {
      if (k + 1 < parts.size() && parts[k] == left && parts[k + 1] == right) {
        merged.push_back(left + right);
        ++k;
      } else {
        merged.push_back(parts[k]);
      }
    }
    parts = std::move(merged);
  }
  cache_[mapped] = parts;
  return parts;
}

int64_t ByteLevelBpeTokenizer::Id(const std::string& token) const {
  auto it = vocab_.find(token);
  return it != vocab_.end() ? it->second : unk_;
}

std::vector<int64_t> ByteLevelBpeTokenizer::Encode(const std::string& text) const {
  std::vector<int64_t> ids;
  for (const std::string& word : PreTokenize(text)) {
    std::string mapped;
    for (unsigned char c : word) mapped += byte_to_unicode_[c];
    for (const std::string& piece : Bpe(mapped)) ids.push_back(Id(piece));
  }
  return ids;
}

Encoding ByteLevelBpeTokenizer::EncodePair(const std::string& premise, const std::string& hypothesis) const {
  Encoding e;
  e.ids.push_back(bos_);
  for (int64_t id : Encode(premise)) e.ids.push_back(id);
  e.ids.push_back(eos_);
  e.ids.push_back(eos_);
  for (int64_t id : Encode(hypothesis)) e.ids.push_back(id);
  e.ids.push_back(eos_);
  e.type_ids.assign(e.ids.size(), 0);
  return e;
}

WordPieceTokenizer::WordPieceTokenizer(const std::string& vocab_txt, bool lower_case) : lower_case_(lower_case) {
  if (!core::FileExists(vocab_txt)) throw core::InputError("tokenizer file '" + vocab_txt + "' not found", "export the model's vocab.txt beside it");
  std::istringstream in(core::ReadFile(vocab_txt));
  std::string line;
  int64_t id = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    vocab_.emplace(line, id++);
  }
  for (const char* needed : {"[CLS]", "[SEP]", "[PAD]", "[UNK]"}) {
    if (!vocab_.count(needed)) throw core::FormatError(vocab_txt + ": no " + std::string(needed) + " token", "is this a WordPiece vocab.txt?");
  }
  cls_ = vocab_["[CLS]"];
  sep_ = vocab_["[SEP]"];
  pad_ = vocab_["[PAD]"];
  unk_ = vocab_["[UNK]"];
}

int64_t WordPieceTokenizer::Id(const std::string& token) const {
  auto it = vocab_.find(token);
  return it != vocab_.end() ? it->second : unk_;
}

std::vector<int64_t> WordPieceTokenizer::Encode(const std::string& text) const {
  // Basic tokenisation: split on white space; ASCII punctuation is a token of its own.
  std::vector<std::string> words;
  std::string current;
  for (unsigned char c : text) {
    if (std::isspace(c)) {
      if (!current.empty()) words.push_back(current);
      current.clear();
    } else if (c < 0x80 && std::ispunct(c)) {
      if (!current.empty()) words.push_back(current);
      current.clear();
      words.emplace_back(1, static_cast<char>(c));
    } else {
      current += static_cast<char>(lower_case_ && c < 0x80 ? std::tolower(c) : c);
    }
  }
  if (!current.empty()) words.push_back(current);
  std::vector<int64_t> ids;
  for (const std::string& word : words) {
    if (word.size() > 100) { ids.push_back(unk_); continue; }
    std::vector<int64_t> pieces;
    size_t start = 0;
    bool ok = true;
    while (start < word.size()) {
      size_t end = word.size();
      int64_t found = -1;
      while (end > start) {
        const std::string piece = (start > 0 ? "##" : "") + word.substr(start, end - start);
        auto it = vocab_.find(piece);
        if (it != vocab_.end()) { found = it->second; break; }
        --end;
      }
      if (found < 0) { ok = false; break; }
      pieces.push_back(found);
      start = end;
    }
    if (ok) ids.insert(ids.end(), pieces.begin(), pieces.end());
    else ids.push_back(unk_);
  }
  return ids;
}

Encoding WordPieceTokenizer::EncodePair(const std::string& premise, const std::string& hypothesis) const {
  Encoding e;
  e.ids.push_back(cls_);
  for (int64_t id : Encode(premise)) e.ids.push_back(id);
  e.ids.push_back(sep_);
  e.type_ids.assign(e.ids.size(), 0);
  for (int64_t id : Encode(hypothesis)) e.ids.push_back(id);
  e.ids.push_back(sep_);
  e.type_ids.resize(e.ids.size(), 1);
  return e;
}

std::unique_ptr<Tokenizer> LoadTokenizer(const std::string& dir, bool lower_case) {
  if (core::FileExists(dir + "/vocab.json") && core::FileExists(dir + "/merges.txt")) {
    return std::make_unique<ByteLevelBpeTokenizer>(dir + "/vocab.json", dir + "/merges.txt");
  }
  if (core::FileExists(dir + "/vocab.txt")) return std::make_unique<WordPieceTokenizer>(dir + "/vocab.txt", lower_case);
  throw core::InputError("no tokenizer files in '" + dir + "' (vocab.json + merges.txt, or vocab.txt)",
                         "save the tokenizer beside the TorchScript model (docs/tools/csi-command.md, Language models)");
}

}  // namespace csi::language
