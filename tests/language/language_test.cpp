// lib/language: WordNet lookups, the lexical backend on the paper's commands, the selector's
// threshold rules, both tokenizers against hand-worked ids, and the TorchScript NLI backend on
// models generated here (tests/language/make_nli_models.py, Debian's python3-torch).
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "language/lexical_entailment.h"
#include "language/nli_entailment.h"
#include "language/skill_selector.h"
#include "language/tokenizer.h"

namespace fs = std::filesystem;
using namespace csi::language;

namespace {

std::shared_ptr<const WordNet> OpenWordNet() {
  static std::shared_ptr<const WordNet> wordnet = [] {
    const std::string dir = WordNet::DefaultDirectory();
    return csi::core::FileExists(dir + "/index.noun") ? std::make_shared<const WordNet>(dir) : nullptr;
  }();
  return wordnet;
}

#define REQUIRE_WORDNET()                                                               \
  auto wordnet = OpenWordNet();                                                         \
  if (!wordnet) GTEST_SKIP() << "WordNet not installed (apt-get install wordnet-base)"

// The H-Interaction and H-Locomotion skills with the captions of data/skills.
std::vector<SkillCaptions> PaperSkills() {
  return {{"Dance", {"dance with expressive arms"}},
          {"Hand Shake", {"shake hands with the right hand", "greet someone with a handshake"}},
          {"Stand Still", {"stand still", "stay in place without moving", "remain idle"}},
          {"Walk Forward", {"walk forward", "walk straight ahead", "walk normally at an ordinary pace"}},
          {"Wave Hello", {"wave hello with the right hand", "wave to someone"}},
          {"Walk Proudly", {"walk proudly", "a confident macho walk", "strut arrogantly"}},
          {"Walk Happily", {"walk happily", "a cheerful walk", "walk in a joyful mood"}},
          {"Zombie", {"walk like a zombie", "act as a scary undead creature"}},
          {"Walk Backward", {"walk backward", "step back"}},
          {"Run", {"run", "jog forward"}},
          {"Jump", {"jump forward", "jump"}}};
}

// Scores fixed per hypothesis text, for the selector's rules.
class FixedScorer : public EntailmentScorer {
 public:
  explicit FixedScorer(std::map<std::string, double> scores) : scores_(std::move(scores)) {}
  std::vector<double> Score(const std::string&, const std::vector<std::string>& hypotheses) override {
    std::vector<double> out;
    for (const auto& h : hypotheses) out.push_back(scores_.count(h) ? scores_[h] : 0.0);
    return out;
  }
  std::string name() const override { return "fixed"; }

 private:
  std::map<std::string, double> scores_;
};

}  // namespace

TEST(WordNet, SynsetsBaseFormsAndPointers) {
  REQUIRE_WORDNET();
  const auto dogs = wordnet->Synsets("dog", PartOfSpeech::kNoun);
  ASSERT_FALSE(dogs.empty());
  const Synset& dog = wordnet->Get(dogs[0]);
  EXPECT_NE(std::find(dog.lemmas.begin(), dog.lemmas.end(), "dog"), dog.lemmas.end());
  EXPECT_NE(dog.gloss.find("domesticated"), std::string::npos) << dog.gloss;
  bool canine = false;  // dog's hypernyms include canine
  for (const Pointer& p : dog.pointers) {
    if (p.symbol != "@") continue;
    for (const auto& l : wordnet->Get(p.target).lemmas) canine = canine || l == "canine";
  }
  EXPECT_TRUE(canine);
  auto has = [](const std::vector<std::string>& v, const char* x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  EXPECT_TRUE(has(wordnet->BaseForms("running", PartOfSpeech::kVerb), "run"));  // exception list
  EXPECT_TRUE(has(wordnet->BaseForms("jumping", PartOfSpeech::kVerb), "jump"));  // detachment rule
  EXPECT_TRUE(has(wordnet->BaseForms("geese", PartOfSpeech::kNoun), "goose"));
  EXPECT_TRUE(has(wordnet->BaseForms("hopped", PartOfSpeech::kVerb), "hop"));
  EXPECT_TRUE(wordnet->BaseForms("xqzzy", PartOfSpeech::kNoun).empty());
  EXPECT_TRUE(wordnet->Synsets("xqzzy", PartOfSpeech::kNoun).empty());
  EXPECT_TRUE(wordnet->IsLemma("stand_still", PartOfSpeech::kVerb));
}

TEST(WordNet, MissingDatabaseIsAnInputErrorWithAHint) {
  try {
    WordNet("/nonexistent/wordnet");
    FAIL();
  } catch (const csi::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/wordnet/index.noun"), std::string::npos);
    EXPECT_NE(e.hint().find("wordnet-base"), std::string::npos);
  }
}

TEST(LexicalEntailment, TermsNegationAndCollocations) {
  REQUIRE_WORDNET();
  LexicalEntailment lex(wordnet);
  auto terms = lex.Terms("Don't walk, just stand still!");
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_EQ(terms[0].word, "walk");
  EXPECT_TRUE(terms[0].negated);
  EXPECT_EQ(terms[1].word, "stand_still");  // the clause break ended the negation
  EXPECT_FALSE(terms[1].negated);
  terms = lex.Terms("Don\u2019t jump. Walk\u2014run");  // a typographic apostrophe negates; a dash is no apostrophe
  ASSERT_EQ(terms.size(), 3u);
  EXPECT_TRUE(terms[0].negated);
  EXPECT_EQ(terms[1].word, "walk");
  EXPECT_EQ(terms[2].word, "run");
  terms = lex.Terms("Show me your jumping skills");  // stop and command words go
  ASSERT_EQ(terms.size(), 1u);
  EXPECT_NE(std::find(terms[0].lemmas.begin(), terms[0].lemmas.end(), "jump"), terms[0].lemmas.end());
}

TEST(LexicalEntailment, SimilarityOrdersSynonymsRelativesAntonymsAndStrangers) {
  REQUIRE_WORDNET();
  LexicalEntailment lex(wordnet);
  auto term = [&](const char* w) { return lex.Terms(w).at(0); };
  EXPECT_DOUBLE_EQ(lex.Similarity(term("jumping"), term("jump")), 1.0);
  const double synonym = lex.Similarity(term("leap"), term("jump"));
  EXPECT_GT(synonym, 0.7);
  EXPECT_LT(lex.Similarity(term("left"), term("right")), 0.0);     // antonyms
  EXPECT_LT(lex.Similarity(term("forward"), term("backward")), 0.0);
  EXPECT_LT(lex.Similarity(term("walk"), term("dance")), 0.3);     // siblings are not synonyms
  EXPECT_EQ(lex.Similarity(term("banana"), term("wave")), 0.0);
}

TEST(LexicalEntailment, ThePapersThreeCommandsPickTheirSkills) {
  REQUIRE_WORDNET();
  ZeroShotSkillSelector selector(PaperSkills(), std::make_shared<LexicalEntailment>(wordnet));
  EXPECT_EQ(selector.Select("Act as if you're a scary character").ranked[0].name, "Zombie");
  EXPECT_EQ(selector.Select("Return to normal walking style").ranked[0].name, "Walk Forward");
  EXPECT_EQ(selector.Select("Show me your jumping skills").ranked[0].name, "Jump");
  // Negation moves the choice away from the negated skill.
  EXPECT_EQ(selector.Select("Stop walking and stand still").ranked[0].name, "Stand Still");
  EXPECT_EQ(selector.Select("Don't move").ranked[0].name, "Stand Still");
  // An unrelated text entails nothing.
  EXPECT_LT(selector.Select("the quarterly tax report").confidence, 0.2);
}

TEST(ZeroShotSkillSelector, RanksAndAppliesTheThresholdRules) {
  auto scorer = std::make_shared<FixedScorer>(std::map<std::string, double>{{"walk", 0.3}, {"jump high", 0.6}, {"jump", 0.2}});
  std::vector<SkillCaptions> skills = {{"Walk", {"walk"}}, {"Jump", {"jump high"}}, {"Stand", {"stand"}}};
  SelectorOptions options;
  options.threshold = 0.5;
  ZeroShotSkillSelector selector(skills, scorer, options);
  Selection s = selector.Select("anything", 2);
  ASSERT_EQ(s.ranked.size(), 3u);
  EXPECT_EQ(s.ranked[0].name, "Jump");  // the best caption of a skill is its score
  EXPECT_DOUBLE_EQ(s.ranked[0].score, 0.6);
  EXPECT_EQ(s.ranked[0].caption, "jump high");
  EXPECT_EQ(s.ranked[1].name, "Walk");
  EXPECT_TRUE(s.confident);
  EXPECT_EQ(s.selected, 1);
  EXPECT_EQ(s.ToJson()["best"], "Jump");

  options.threshold = 0.9;  // unsure: the current skill stays, else the fallback, else the best
  EXPECT_EQ(ZeroShotSkillSelector(skills, scorer, options).Select("x", 2).selected, 2);
  options.fallback = 0;
  EXPECT_EQ(ZeroShotSkillSelector(skills, scorer, options).Select("x").selected, 0);
  options.fallback = -1;
  Selection unsure = ZeroShotSkillSelector(skills, scorer, options).Select("x");
  EXPECT_FALSE(unsure.confident);
  EXPECT_EQ(unsure.selected, 1);

  options.fallback = 7;
  EXPECT_THROW(ZeroShotSkillSelector(skills, scorer, options), csi::core::UsageError);
  options.fallback = -1;
  options.hypothesis_template = "no slot";
  EXPECT_THROW(ZeroShotSkillSelector(skills, scorer, options), csi::core::UsageError);
}

TEST(ZeroShotSkillSelector, AppliesTheHypothesisTemplate) {
  auto scorer = std::make_shared<FixedScorer>(std::map<std::string, double>{{"This example is walk.", 0.9}});
  SelectorOptions options;
  options.hypothesis_template = "This example is {}.";
  ZeroShotSkillSelector selector({{"Walk", {"walk"}}, {"Jump", {"jump"}}}, scorer, options);
  EXPECT_EQ(selector.Select("x").ranked[0].name, "Walk");
}

class TokenizerFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("csi_tok_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(TokenizerFiles, ByteLevelBpeMatchesHandWorkedIds) {
  // "Ġ" (U+0120) is the space byte in GPT-2's byte map.
  const std::string vocab = Write("vocab.json", R"({"<s>":0,"<pad>":1,"</s>":2,"<unk>":3,
      "h":4,"e":5,"l":6,"o":7,"\u0120":8,"w":9,"r":10,"d":11,"'":12,"s":13,"1":14,"2":15,
      "he":16,"ll":17,"hell":18,"hello":19,"\u0120w":20,"or":21,"\u0120wor":22,"\u0120world":23,"'s":24,"12":25})");
  const std::string merges = Write("merges.txt", "#version: 0.2\nh e\nl l\nhe ll\nhell o\n\u0120 w\no r\n\u0120w or\n\u0120wor ld\n' s\n1 2\n");
  ByteLevelBpeTokenizer bpe(vocab, merges);
  // hello -> h e l l o -> he l l o -> he ll o -> hell o -> hello; " world" -> Ġw or l d -> Ġwor l d;
  // "ld" is not a merge, so Ġwor l d stay; "'s" is its own pre-token; "12" one digit run.
  EXPECT_EQ(bpe.Encode("hello world's 12"),
            (std::vector<int64_t>{19, 22, 6, 11, 24, 8, 25}));
  EXPECT_EQ(bpe.Encode("hello"), (std::vector<int64_t>{19}));
  EXPECT_EQ(bpe.Encode("x"), (std::vector<int64_t>{3}));  // unknown piece
  Encoding pair = bpe.EncodePair("hello", "hello");
  EXPECT_EQ(pair.ids, (std::vector<int64_t>{0, 19, 2, 2, 19, 2}));
  EXPECT_EQ(bpe.pad_id(), 1);
}

TEST_F(TokenizerFiles, WordPieceMatchesHandWorkedIds) {
  const std::string vocab = Write("vocab.txt", "[PAD]\n[UNK]\n[CLS]\n[SEP]\njump\n##ing\nthe\n!\nrobot\n##s\n");
  WordPieceTokenizer wp(vocab);
  EXPECT_EQ(wp.Encode("Jumping robots!"), (std::vector<int64_t>{4, 5, 8, 9, 7}));
  EXPECT_EQ(wp.Encode("the zebra"), (std::vector<int64_t>{6, 1}));  // no split of "zebra": [UNK]
  Encoding pair = wp.EncodePair("jump", "the robot");
  EXPECT_EQ(pair.ids, (std::vector<int64_t>{2, 4, 3, 6, 8, 3}));
  EXPECT_EQ(pair.type_ids, (std::vector<int64_t>{0, 0, 0, 1, 1, 1}));
  EXPECT_THROW(LoadTokenizer(dir_.string() + "/none"), csi::core::InputError);
  EXPECT_THROW(WordPieceTokenizer(Write("bad.txt", "a\nb\n")), csi::core::FormatError);
}

class NliModels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("csi_nli_" + std::to_string(::getpid()));
    const std::string command = std::string(CSI_PYTHON3) + " -c 'import torch' 2>/dev/null && " + CSI_PYTHON3 + " " +
                                CSI_SOURCE_DIR + "/tests/language/make_nli_models.py " + dir_.string();
    available_ = std::system(command.c_str()) == 0;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override {
    if (!available_) GTEST_SKIP() << "python3-torch not installed: cannot generate the test models (apt-get install python3-torch)";
  }
  static fs::path dir_;
  static bool available_;
};
fs::path NliModels::dir_;
bool NliModels::available_ = false;

TEST_F(NliModels, KnownWeightsGiveKnownOrderAndConfigLabels) {
  NliEntailment nli((dir_ / "known").string());
  EXPECT_EQ(nli.entailment_index(), 0);  // from config.json's id2label
  EXPECT_EQ(nli.contradiction_index(), 2);
  const std::vector<std::string> hypotheses = {"This example is wave.", "This example is jump.", "This example is walk."};
  torch::Tensor logits = nli.Logits("whatever the user says", hypotheses);
  ASSERT_EQ(logits.sizes(), (std::vector<int64_t>{3, 3}));
  EXPECT_FLOAT_EQ(logits[1][0].item<float>(), 4.0f);  // one "Ġjump" token
  EXPECT_FLOAT_EQ(logits[2][0].item<float>(), 2.0f);
  const std::vector<double> scores = nli.Score("whatever the user says", hypotheses);
  EXPECT_NEAR(scores[0], 0.5, 1e-6);                       // logits 0 vs 0
  EXPECT_NEAR(scores[1], 1.0 / (1.0 + std::exp(-4.0)), 1e-6);
  EXPECT_GT(scores[1], scores[2]);
  EXPECT_GT(scores[2], scores[0]);
  ZeroShotSkillSelector selector({{"Wave", {"wave"}}, {"Jump", {"jump"}}, {"Walk", {"walk"}}},
                                 std::make_shared<NliEntailment>((dir_ / "known").string()),
                                 SelectorOptions{0.0, -1, "This example is {}."});
  EXPECT_EQ(selector.Select("anything").ranked[0].name, "Jump");
}

TEST_F(NliModels, TraceShapePadsEveryBatchAndGivesTheSameScores) {
  const fs::path fixed = dir_ / "known_fixed";
  fs::create_directories(fixed);
  for (const char* f : {"model.pt", "vocab.json", "merges.txt"}) fs::copy_file(dir_ / "known" / f, fixed / f, fs::copy_options::overwrite_existing);
  std::ofstream(fixed / "config.json") << R"({"id2label": {"0": "entailment", "1": "neutral", "2": "contradiction"}, "csi_trace_shape": [2, 40]})";
  const std::vector<std::string> hypotheses = {"This example is wave.", "This example is jump.", "This example is walk."};
  NliEntailment flexible((dir_ / "known").string()), traced(fixed.string());
  EXPECT_EQ(flexible.Score("a premise", hypotheses), traced.Score("a premise", hypotheses));
  EXPECT_THROW(traced.Score(std::string(200, 'x'), hypotheses), csi::core::UsageError);  // longer than the trace
}

TEST_F(NliModels, RandomTransformerWithTypeIdsHasTheRightShapes) {
  NliEntailment nli((dir_ / "random").string(), "cpu", 2);  // batches of 2: padding across batches
  const std::vector<std::string> hypotheses = {"this example is jump.", "walking", "this is walk"};
  torch::Tensor logits = nli.Logits("jumping", hypotheses);
  ASSERT_EQ(logits.sizes(), (std::vector<int64_t>{3, 3}));
  EXPECT_TRUE(torch::isfinite(logits).all().item<bool>());
  for (double s : nli.Score("jumping", hypotheses)) {
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, 1.0);
  }
}

TEST(NliEntailment, MissingModelIsAnInputError) {
  EXPECT_THROW(NliEntailment("/nonexistent/model"), csi::core::InputError);
}
