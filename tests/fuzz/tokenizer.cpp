// Fuzz target: a language model's tokenizer files, as csi-command --nli_model loads them beside
// the TorchScript model, then a command and a caption encoded as the NLI pair. The input's first
// byte picks the kind: even, byte-level BPE (vocab.json NUL merges.txt); odd, WordPiece
// (vocab.txt); the last NUL-separated part is the text pair's premise.
#include "fuzz_util.h"
#include "language/tokenizer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool wordpiece = data[0] % 2 == 1;
  const auto parts = csi::fuzz::SplitAtNul(data + 1, size - 1, 3);
  const std::string dir = wordpiece ? csi::fuzz::AsDirectory({{"vocab.txt", parts[0]}})
                                    : csi::fuzz::AsDirectory({{"vocab.json", parts[0]}, {"merges.txt", parts[1]}});
  csi::fuzz::Expect([&] {
    auto tokenizer = csi::language::LoadTokenizer(dir);
    tokenizer->Encode(parts[2]);
    tokenizer->EncodePair(parts[2], "walk forward, then stop! Don't run.");
  });
  return 0;
}
