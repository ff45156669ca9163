#include "language/lexical_entailment.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace csi::language {
namespace {

// Function words and the words of a command that say how to ask, not what to do.
const std::set<std::string>& StopWords() {
  static const std::set<std::string> kWords = {
      "a", "an", "the", "and", "or", "but", "to", "of", "in", "on", "at", "by", "for", "with", "from", "into", "onto",
      "as", "if", "like", "is", "are", "be", "been", "being", "am", "was", "were", "i", "me", "my", "myself", "you",
      "your", "yours", "yourself", "we", "us", "our", "it", "its", "this", "that", "these", "those", "there", "here",
      "then", "than", "so", "some", "any", "all", "just", "very", "really", "please", "now", "again", "can", "could",
      "would", "should", "will", "shall", "may", "might", "must", "do", "does", "did", "doing", "done", "make", "let",
      "go", "going", "get", "start", "begin", "keep", "continue", "try", "show", "perform", "act", "pretend", "want",
      "wanna", "need", "time", "one", "someone", "somebody", "something", "robot", "skill", "skills", "style", "way",
      "manner", "mode", "bit", "little", "kind", "sort", "while", "what", "how", "return", "resume", "switch",
      "change", "okay", "ok", "hey", "also", "too", "bit", "lot", "he", "she", "they", "them", "their", "his", "her",
      "some", "about", "over", "who", "which", "yeah", "right_now", "give", "see", "look", "good", "nice", "okay",
      "well", "same", "own", "thing", "things", "kinda", "sorta", "gonna", "up"};
  return kWords;
}

// Words that negate what follows them up to the end of the clause.
bool IsNegator(const std::string& w) {
  return w == "not" || w == "no" || w == "never" || w == "stop" || w == "quit" || w == "cease" || w == "without" ||
         w == "nor" || w == "dont" || w == "halt";
}
bool EndsClause(const std::string& w) { return w == "," || w == "." || w == ";" || w == "!" || w == "?" || w == "and" || w == "but" || w == "instead" || w == "then"; }

// Lower case words and clause punctuation; "don't" -> "do not", "you're" -> "you".
std::vector<std::string> Words(const std::string& text) {
  std::string s;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
    const bool curly = text.compare(i, 3, "\xe2\x80\x99") == 0;  // U+2019, the typographic apostrophe
    if (c == '\'' || curly) {
      if (curly) i += 2;
      if (!s.empty() && s.back() == 'n' && i + 1 < text.size() && std::tolower(static_cast<unsigned char>(text[i + 1])) == 't') {
        s.back() = ' ';
        s += " not ";
        ++i;
      } else {  // 're 's 'm 'll 've 'd: skip the clitic
        while (i + 1 < text.size() && std::isalpha(static_cast<unsigned char>(text[i + 1]))) ++i;
      }
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c))) s += c;
    else if (c == ',' || c == '.' || c == ';' || c == '!' || c == '?') s += std::string(" ") + c + " ";
    else s += ' ';
  }
  std::vector<std::string> out;
  size_t at = 0;
  while (at < s.size()) {
    while (at < s.size() && s[at] == ' ') ++at;
    size_t end = s.find(' ', at);
    if (end == std::string::npos) end = s.size();
    if (end > at) out.push_back(s.substr(at, end - at));
    at = end;
  }
  // "can not" / "won't" leave "ca"/"wo": harmless stop-like fragments.
  return out;
}

// The definition part of a gloss (before the first example or ';').
std::string Definition(const std::string& gloss) {
  size_t end = std::min(gloss.find(';'), gloss.find('"'));
  return gloss.substr(0, end);
}

constexpr int kSensesPerPos = 3;       // rarer senses add more noise than recall
constexpr double kSenseDecay = 0.9;    // weight of sense k+1 against sense k
constexpr double kHop = 0.8;           // strength kept per WordNet link
constexpr double kSynonym = 0.9;       // two words sharing a synset
constexpr double kGloss = 0.35;        // one word in the other's definition

bool IsNearLink(const std::string& s) {
  return s == "@" || s == "~" || s == "@i" || s == "~i" || s == "&" || s == "+" || s == "\\" || s == "^" || s == "$" ||
         s == "*" || s == "<" || s == "=" || s == ">";
}
bool IsTaxonomyLink(const std::string& s) { return s == "@" || s == "~" || s == "&"; }

}  // namespace

LexicalEntailment::LexicalEntailment(std::shared_ptr<const WordNet> wordnet) : wordnet_(std::move(wordnet)) {}

std::vector<Term> LexicalEntailment::Terms(const std::string& text) const {
  const std::vector<std::string> words = Words(text);
  const auto& stop = StopWords();
  auto lemmas_of = [&](const std::string& w) {
    std::vector<std::string> out;
    for (int p = 0; p < kPartsOfSpeech; ++p) {
      for (const std::string& base : wordnet_->BaseForms(w, static_cast<PartOfSpeech>(p))) {
        if (std::find(out.begin(), out.end(), base) == out.end()) out.push_back(base);
      }
    }
    if (out.empty()) out.push_back(w);
    return out;
  };
  auto is_content = [&](const std::string& w) { return !stop.count(w) && !IsNegator(w) && !EndsClause(w) && w != "not"; };
  std::vector<Term> terms;
  bool negating = false;
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (EndsClause(w)) { negating = false; continue; }
    if (IsNegator(w)) { negating = true; continue; }
    // A WordNet collocation of two or three content words ("stand still", "shake hands").
    size_t used = 1;
    std::string joined = w;
    for (size_t n = 3; n >= 2; --n) {
      if (i + n > words.size()) continue;
      std::string candidate = words[i];
      bool all_content = is_content(words[i]);
      std::vector<std::string> base_first = lemmas_of(words[i]);
      for (size_t k = 1; k < n; ++k) {
        candidate += "_" + words[i + k];
        all_content = all_content && is_content(words[i + k]);
      }
      // Try the first word's base forms too: "standing still" -> stand_still.
      for (const std::string& head : base_first) {
        std::string c = head + candidate.substr(words[i].size());
        bool known = false;
        for (int p = 0; p < kPartsOfSpeech && !known; ++p) known = wordnet_->IsLemma(c, static_cast<PartOfSpeech>(p));
        if (all_content && known) { joined = c; used = n; break; }
      }
      if (used > 1) break;
    }
    if (used == 1 && !is_content(w)) continue;
    Term term;
    term.word = joined;
    term.negated = negating;
    term.lemmas = lemmas_of(used > 1 ? joined : w);
    terms.push_back(std::move(term));
    i += used - 1;
  }
  return terms;
}

const LexicalEntailment::Concept& LexicalEntailment::ConceptOf(const Term& term) {
  auto found = concepts_.find(term.word);
  if (found != concepts_.end()) return found->second;
  Concept c;
  std::map<SynsetId, double> direct;
  for (const std::string& lemma : term.lemmas) {
    for (int p = 0; p < kPartsOfSpeech; ++p) {
      const auto synsets = wordnet_->Synsets(lemma, static_cast<PartOfSpeech>(p));
      double weight = 1.0;
      for (size_t k = 0; k < synsets.size() && k < kSensesPerPos; ++k, weight *= kSenseDecay) {
        direct[synsets[k]] = std::max(direct[synsets[k]], weight);
      }
    }
  }
  auto raise = [&](const SynsetId& id, double v) { c.near[id] = std::max(c.near[id], v); };
  for (const auto& [id, weight] : direct) {
    raise(id, weight);
    const Synset& s = wordnet_->Get(id);
    // Only the main sense's definition: rarer senses' glosses matched too much by chance.
    if (weight == 1.0) {
      for (const Term& g : Terms(Definition(s.gloss))) c.gloss_words.insert(g.lemmas.begin(), g.lemmas.end());
    }
    for (const Pointer& p : s.pointers) {
      if (p.symbol == "!") c.antonyms.insert(p.target);
      if (!IsNearLink(p.symbol)) continue;
      raise(p.target, weight * kHop);
      const Synset& t = wordnet_->Get(p.target);
      for (const Pointer& q : t.pointers) {
        // Satellite adjectives carry their antonyms on the head they are similar to.
        if (p.symbol == "&" && q.symbol == "!") c.antonyms.insert(q.target);
        // Two links in one direction only (grandparent, grandchild): up then down would make
        // every sibling ("walk", "dance": both "move") a near word.
        if (IsTaxonomyLink(p.symbol) && q.symbol == p.symbol) raise(q.target, weight * kHop * kHop);
      }
    }
  }
  for (const auto& [id, weight] : direct) {
    c.near[id] = weight;  // direct senses keep their own weight
    // Derived and pertaining forms ("proudly" -> "proud") also count as the word in a gloss.
    for (const Pointer& p : wordnet_->Get(id).pointers) {
      if (p.symbol != "+" && p.symbol != "\\") continue;
      for (const std::string& l : wordnet_->Get(p.target).lemmas) c.forms.insert(l);
    }
  }
  c.forms.insert(term.lemmas.begin(), term.lemmas.end());
  c.direct = std::move(direct);
  return concepts_.emplace(term.word, std::move(c)).first->second;
}

double LexicalEntailment::Similarity(const Term& a, const Term& b) {
  for (const std::string& x : a.lemmas)
    if (std::find(b.lemmas.begin(), b.lemmas.end(), x) != b.lemmas.end()) return 1.0;
  const Concept& ca = ConceptOf(a);
  const Concept& cb = ConceptOf(b);
  // Antonyms: a direct sense of one is an antonym of a direct sense of the other.
  auto opposed = [](const Concept& x, const Concept& y) {
    for (const SynsetId& id : x.antonyms) {
      if (y.direct.count(id)) return true;
    }
    return false;
  };
  if (opposed(ca, cb) || opposed(cb, ca)) return -1.0;
  // One word's own sense within the other's reach (not two words sharing a neighbour).
  double best = 0.0;
  auto reach = [&](const Concept& from, const Concept& to) {
    for (const auto& [id, weight] : from.direct) {
      auto it = to.near.find(id);
      if (it != to.near.end()) best = std::max(best, kSynonym * weight * it->second);
    }
  };
  reach(ca, cb);
  reach(cb, ca);
  for (const std::string& x : ca.forms)
    if (cb.gloss_words.count(x)) best = std::max(best, kGloss);
  for (const std::string& x : cb.forms)
    if (ca.gloss_words.count(x)) best = std::max(best, kGloss);
  return best;
}

std::vector<double> LexicalEntailment::Score(const std::string& premise, const std::vector<std::string>& hypotheses) {
  const std::vector<Term> command = Terms(premise);
  std::vector<std::vector<Term>> captions;
  for (const std::string& h : hypotheses) captions.push_back(Terms(h));
  // Distinctiveness: a word found in few of the candidates says more about which one is meant.
  auto shares_lemma = [](const Term& x, const Term& y) {
    for (const std::string& l : x.lemmas)
      if (std::find(y.lemmas.begin(), y.lemmas.end(), l) != y.lemmas.end()) return true;
    return false;
  };
  const double n = static_cast<double>(hypotheses.size());
  std::vector<double> scores;
  for (const auto& caption : captions) {
    if (caption.empty() || command.empty()) { scores.push_back(0.0); continue; }
    double covered = 0, total = 0;
    std::vector<double> explained(command.size(), 0.0);
    for (const Term& h : caption) {
      int df = 0;
      for (const auto& other : captions)
        df += std::any_of(other.begin(), other.end(), [&](const Term& t) { return shares_lemma(t, h); }) ? 1 : 0;
      const double weight = std::log(1.0 + n / std::max(df, 1));
      // Polarity: "without moving" in a caption agrees with "don't move" in the command.
      double positive = 0.0, against = 0.0;
      bool any_positive = false;
      for (size_t i = 0; i < command.size(); ++i) {
        const double s = Similarity(command[i], h);
        if (command[i].negated != h.negated) {
          against = std::max(against, s);
        } else {
          positive = any_positive ? std::max(positive, s) : s;
          any_positive = true;
          explained[i] = std::max(explained[i], s);
        }
      }
      const double match = against > std::max(positive, 0.0) ? -against : positive;
      covered += weight * match;
      total += weight;
    }
    double explained_share = 0;
    int positive_terms = 0;
    for (size_t i = 0; i < command.size(); ++i) {
      explained_share += explained[i];
      ++positive_terms;
    }
    explained_share = positive_terms ? explained_share / positive_terms : 0.0;
    scores.push_back(std::clamp(0.7 * covered / total + 0.3 * explained_share, 0.0, 1.0));
  }
  return scores;
}

}  // namespace csi::language
