// Read-only access to a WordNet 3.0 database in its original "dict" layout (Debian's
// wordnet-base installs it in /usr/share/wordnet): index.POS, data.POS, POS.exc.
// The data files are addressed by byte offset (a synset's id is its offset), so a lookup is a
// binary search in the sorted index and one seek; nothing is parsed up front.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace csi::language {

enum class PartOfSpeech { kNoun = 0, kVerb = 1, kAdjective = 2, kAdverb = 3 };
constexpr int kPartsOfSpeech = 4;

struct SynsetId {
  PartOfSpeech pos = PartOfSpeech::kNoun;
  uint32_t offset = 0;
  bool operator==(const SynsetId& o) const { return pos == o.pos && offset == o.offset; }
  bool operator<(const SynsetId& o) const { return pos != o.pos ? pos < o.pos : offset < o.offset; }
};

struct Pointer {
  std::string symbol;  // WordNet's pointer symbol: "@" hypernym, "~" hyponym, "!" antonym, "+", "&", ...
  SynsetId target;
};

struct Synset {
  SynsetId id;
  std::vector<std::string> lemmas;  // lower case, '_' between the words of a collocation
  std::vector<Pointer> pointers;
  std::string gloss;                // definition and examples
};

// Not thread-safe: lookups fill a cache.
class WordNet {
 public:
  // The directory holding index.noun, data.noun, ...; throws InputError naming the missing file
  // with a hint (apt-get install wordnet-base) when the database is absent.
  explicit WordNet(const std::string& dict_dir);
  // $CSI_WORDNET_DIR, else /usr/share/wordnet.
  static std::string DefaultDirectory();

  // Base forms of `word` in `pos` that WordNet knows (the morphy algorithm: exception lists, then
  // the detachment rules), the word itself first when it is a lemma.
  std::vector<std::string> BaseForms(const std::string& word, PartOfSpeech pos) const;
  // The synsets of a lemma in `pos`, most frequent sense first.
  std::vector<SynsetId> Synsets(const std::string& lemma, PartOfSpeech pos) const;
  bool IsLemma(const std::string& lemma, PartOfSpeech pos) const { return !IndexLine(lemma, pos).empty(); }
  // The synset record (cached after the first read); throws FormatError on a corrupt record.
  const Synset& Get(const SynsetId& id) const;

 private:
  std::string IndexLine(const std::string& lemma, PartOfSpeech pos) const;

  std::string dir_;
  std::string index_[kPartsOfSpeech];  // whole index files without the licence header
  std::vector<uint32_t> line_starts_[kPartsOfSpeech];  // sorted by lemma (byte order, as WordNet sorts)
  std::unordered_multimap<std::string, std::string> exceptions_[kPartsOfSpeech];
  mutable std::ifstream data_[kPartsOfSpeech];
  mutable std::map<SynsetId, std::unique_ptr<Synset>> cache_;
};

}  // namespace csi::language
