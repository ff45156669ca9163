#include "language/wordnet.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::language {
namespace {

const char* const kNames[kPartsOfSpeech] = {"noun", "verb", "adj", "adv"};

PartOfSpeech FromLetter(char c, const std::string& where) {
  switch (c) {
    case 'n': return PartOfSpeech::kNoun;
    case 'v': return PartOfSpeech::kVerb;
    case 'a': case 's': return PartOfSpeech::kAdjective;
    case 'r': return PartOfSpeech::kAdverb;
  }
  throw core::FormatError(where + ": unknown part of speech '" + std::string(1, c) + "'");
}

// morphy's detachment rules (suffix -> replacement) per part of speech.
const std::vector<std::pair<std::string, std::string>>& Rules(PartOfSpeech pos) {
  static const std::vector<std::pair<std::string, std::string>> kRules[kPartsOfSpeech] = {
      {{"s", ""}, {"ses", "s"}, {"xes", "x"}, {"zes", "z"}, {"ches", "ch"}, {"shes", "sh"}, {"men", "man"}, {"ies", "y"}},
      {{"s", ""}, {"ies", "y"}, {"es", "e"}, {"es", ""}, {"ed", "e"}, {"ed", ""}, {"ing", "e"}, {"ing", ""}},
      {{"er", ""}, {"est", ""}, {"er", "e"}, {"est", "e"}},
      {}};
  return kRules[static_cast<int>(pos)];
}

}  // namespace

std::string WordNet::DefaultDirectory() {
  const char* env = std::getenv("CSI_WORDNET_DIR");
  return env && *env ? env : "/usr/share/wordnet";
}

WordNet::WordNet(const std::string& dict_dir) : dir_(dict_dir) {
  for (int p = 0; p < kPartsOfSpeech; ++p) {
    const std::string index = dir_ + "/index." + kNames[p], data = dir_ + "/data." + kNames[p];
    if (!core::FileExists(index) || !core::FileExists(data)) {
      throw core::InputError("WordNet database not found: '" + (core::FileExists(index) ? data : index) + "' is missing",
                             "install Debian's wordnet-base (apt-get install wordnet-base) or set CSI_WORDNET_DIR");
    }
    // Drop the licence header (lines starting with two spaces) so the rest is sorted.
    std::string text = core::ReadFile(index);
    size_t begin = 0;
    while (begin < text.size() && text.compare(begin, 2, "  ") == 0) {
      const size_t end = text.find('\n', begin);
      begin = end == std::string::npos ? text.size() : end + 1;
    }
    index_[p] = text.substr(begin);
    for (size_t at = 0; at < index_[p].size(); at = index_[p].find('\n', at) + 1) {
      line_starts_[p].push_back(static_cast<uint32_t>(at));
      if (index_[p].find('\n', at) == std::string::npos) break;
    }
    data_[p].open(data, std::ios::binary);
    const std::string exc = dir_ + "/" + kNames[p] + ".exc";
    if (core::FileExists(exc)) {
      std::istringstream in(core::ReadFile(exc));
      std::string line, inflected, base;
      while (std::getline(in, line)) {
        std::istringstream fields(line);
        fields >> inflected;
        while (fields >> base) exceptions_[p].emplace(inflected, base);
      }
    }
  }
}

std::string WordNet::IndexLine(const std::string& lemma, PartOfSpeech pos) const {
  const std::string& text = index_[static_cast<int>(pos)];
  const std::vector<uint32_t>& lines = line_starts_[static_cast<int>(pos)];
  auto key = [&](uint32_t start) { return std::string_view(text).substr(start, text.find(' ', start) - start); };
  auto it = std::lower_bound(lines.begin(), lines.end(), lemma,
                             [&](uint32_t start, const std::string& l) { return key(start) < l; });
  if (it == lines.end() || key(*it) != lemma) return "";
  return text.substr(*it, text.find('\n', *it) - *it);
}

std::vector<SynsetId> WordNet::Synsets(const std::string& lemma, PartOfSpeech pos) const {
  std::vector<SynsetId> out;
  const std::string line = IndexLine(lemma, pos);
  if (line.empty()) return out;
  // lemma pos synset_cnt p_cnt [ptr_symbol...] sense_cnt tagsense_cnt synset_offset...
  std::istringstream in(line);
  std::string word, letter, symbol;
  int synsets = 0, pointers = 0, senses = 0, tagged = 0;
  in >> word >> letter >> synsets >> pointers;
  for (int i = 0; i < pointers && in; ++i) in >> symbol;
  in >> senses >> tagged;
  for (int i = 0; i < synsets && in; ++i) {
    uint32_t offset = 0;
    if (in >> offset) out.push_back({pos, offset});
  }
  if (!in) throw core::FormatError(dir_ + ": corrupt index line for '" + lemma + "'");
  return out;
}

std::vector<std::string> WordNet::BaseForms(const std::string& word, PartOfSpeech pos) const {
  std::vector<std::string> out;
  auto add = [&](const std::string& base) {
    if (!base.empty() && IsLemma(base, pos) && std::find(out.begin(), out.end(), base) == out.end()) out.push_back(base);
  };
  add(word);
  auto range = exceptions_[static_cast<int>(pos)].equal_range(word);
  for (auto it = range.first; it != range.second; ++it) add(it->second);
  for (const auto& [suffix, replacement] : Rules(pos)) {
    if (word.size() > suffix.size() + 1 && word.compare(word.size() - suffix.size(), suffix.size(), suffix) == 0) {
      const std::string stem = word.substr(0, word.size() - suffix.size());
      add(stem + replacement);
      // A doubled final consonant (hopping, stopped, bigger) that the exception lists miss.
      if (replacement.empty() && stem.size() > 2 && stem.back() == stem[stem.size() - 2]) add(stem.substr(0, stem.size() - 1));
    }
  }
  return out;
}

const Synset& WordNet::Get(const SynsetId& id) const {
  auto found = cache_.find(id);
  if (found != cache_.end()) return *found->second;
  const std::string where = dir_ + "/data." + kNames[static_cast<int>(id.pos)] + " at " + std::to_string(id.offset);
  std::ifstream& data = data_[static_cast<int>(id.pos)];
  data.clear();
  data.seekg(id.offset);
  std::string line;
  if (!std::getline(data, line)) throw core::FormatError(where + ": no synset record");
  auto synset = std::make_unique<Synset>();
  synset->id = id;
  const size_t bar = line.find(" | ");
  if (bar != std::string::npos) synset->gloss = line.substr(bar + 3);
  // offset lex_filenum ss_type w_cnt(hex) [word lex_id(hex)]... p_cnt [symbol offset pos source/target]...
  std::istringstream in(line.substr(0, bar));
  uint32_t offset = 0;
  std::string lex_file, type, count_hex;
  in >> offset >> lex_file >> type >> count_hex;
  if (offset != id.offset || type.empty()) throw core::FormatError(where + ": offset does not start a synset record");
  const int words = static_cast<int>(std::strtol(count_hex.c_str(), nullptr, 16));
  for (int i = 0; i < words; ++i) {
    std::string word, lex_id;
    in >> word >> lex_id;
    if (!in) throw core::FormatError(where + ": truncated word list");
    word = word.substr(0, word.find('('));  // adjective markers: galore(ip)
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
    synset->lemmas.push_back(word);
  }
  int pointers = 0;
  in >> pointers;
  for (int i = 0; i < pointers; ++i) {
    Pointer p;
    std::string target_pos, source_target;
    uint32_t target = 0;
    in >> p.symbol >> target >> target_pos >> source_target;
    if (!in || target_pos.empty()) throw core::FormatError(where + ": truncated pointer list");
    p.target = {FromLetter(target_pos[0], where), target};
    synset->pointers.push_back(std::move(p));
  }
  return *cache_.emplace(id, std::move(synset)).first->second;
}

}  // namespace csi::language
