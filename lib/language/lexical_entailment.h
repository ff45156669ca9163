// The built-in entailment backend: lexical-semantic alignment over WordNet (no model download).
// Each content word of a caption is aligned with its best counterpart in the command: the same
// lemma, a synonym, a WordNet neighbour (hypernym, hyponym, derivation, pertainym, similar-to,
// also-see, verb group, entailment), or a word of one's gloss. An antonym or a negated command
// word ("don't walk", "stop running") counts against the caption. The score is the
// distinctiveness-weighted share of the caption that the command covers, blended with the share
// of the command that the caption explains.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "language/entailment.h"
#include "language/wordnet.h"

namespace csi::language {

// A content word of a text after normalisation.
struct Term {
  std::string word;               // as written (lower case; collocations joined by '_')
  std::vector<std::string> lemmas;  // WordNet base forms over all parts of speech (or the word)
  bool negated = false;           // inside the scope of not / no / never / stop / without
};

class LexicalEntailment : public EntailmentScorer {
 public:
  explicit LexicalEntailment(std::shared_ptr<const WordNet> wordnet);

  std::vector<double> Score(const std::string& premise, const std::vector<std::string>& hypotheses) override;
  std::string name() const override { return "lexical-wordnet"; }

  // Content words of `text`: lower case, contractions expanded, stop and command words removed,
  // WordNet collocations joined ("stand still" -> stand_still), negation scopes marked.
  std::vector<Term> Terms(const std::string& text) const;
  // Similarity of two terms in [-1, 1]: 1 same lemma, < 0 antonyms, 0 unrelated.
  double Similarity(const Term& a, const Term& b);

 private:
  struct Concept {
    std::map<SynsetId, double> direct;  // its own senses, weighted by frequency rank
    std::map<SynsetId, double> near;    // synsets within two links, with the strength of the link
    std::set<SynsetId> antonyms;
    std::set<std::string> gloss_words;  // content words of the glosses of its main senses
    std::set<std::string> forms;        // its lemmas and their derived / pertaining forms
  };
  const Concept& ConceptOf(const Term& term);

  std::shared_ptr<const WordNet> wordnet_;
  std::map<std::string, Concept> concepts_;  // by word
};

}  // namespace csi::language
