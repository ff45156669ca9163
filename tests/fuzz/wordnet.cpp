// Fuzz target: a WordNet database (csi-command's built-in lexical entailment reads it from
// /usr/share/wordnet or $CSI_WORDNET_DIR): the input is the verb part, index.verb NUL data.verb
// NUL verb.exc, the other parts of speech empty; then a command scored against captions as
// csi-command scores them, which walks the index, the synset records and their pointers.
#include <memory>

#include "fuzz_util.h"
#include "language/lexical_entailment.h"
#include "language/wordnet.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = csi::fuzz::SplitAtNul(data, size, 3);
  std::vector<std::pair<std::string, std::string>> files = {
      {"index.verb", parts[0]}, {"data.verb", parts[1]}, {"verb.exc", parts[2]}};
  for (const char* pos : {"noun", "adj", "adv"}) {
    files.emplace_back(std::string("index.") + pos, "");
    files.emplace_back(std::string("data.") + pos, "");
  }
  const std::string dir = csi::fuzz::AsDirectory(files);
  csi::fuzz::Expect([&] {
    csi::language::LexicalEntailment entailment(std::make_shared<const csi::language::WordNet>(dir));
    entailment.Score("please walk forward, don't run", {"walk", "run quickly", "stand still", "jumped"});
  });
  return 0;
}
