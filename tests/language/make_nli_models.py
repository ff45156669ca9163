"""Writes two tiny TorchScript NLI models with their tokenizer files for the language tests.

known/   byte-level BPE (vocab.json, merges.txt) and a bag-of-tokens model whose entailment logit
         is 4 per "Ġjump" and 2 per "Ġwalk" token: the scores' order is known. Its config.json puts
         entailment first and contradiction last, so the test also checks that id2label is read.
random/  WordPiece (vocab.txt) and a randomly initialised one-layer transformer taking
         (input_ids, attention_mask, token_type_ids): shapes only.
Usage: python3 make_nli_models.py OUT_DIR
"""
import json
import os
import sys

import torch


def bytes_to_unicode():
    bs = list(range(ord("!"), ord("~") + 1)) + list(range(0xA1, 0xAC + 1)) + list(range(0xAE, 0xFF + 1))
    cs = bs[:]
    n = 0
    for b in range(256):
        if b not in bs:
            bs.append(b)
            cs.append(256 + n)
            n += 1
    return dict(zip(bs, [chr(c) for c in cs]))


class BagOfTokens(torch.nn.Module):
    def __init__(self, vocab_size, rows):
        super().__init__()
        self.table = torch.nn.Embedding(vocab_size, 3)
        with torch.no_grad():
            self.table.weight.zero_()
            for token_id, logits in rows.items():
                self.table.weight[token_id] = torch.tensor(logits)

    def forward(self, input_ids, attention_mask):
        return (self.table(input_ids) * attention_mask.unsqueeze(-1).float()).sum(1)


class TinyTransformer(torch.nn.Module):
    def __init__(self, vocab_size):
        super().__init__()
        self.tokens = torch.nn.Embedding(vocab_size, 16)
        self.types = torch.nn.Embedding(2, 16)
        self.layer = torch.nn.TransformerEncoderLayer(16, 2, 32, batch_first=True)
        self.head = torch.nn.Linear(16, 3)

    def forward(self, input_ids, attention_mask, token_type_ids):
        x = self.tokens(input_ids) + self.types(token_type_ids)
        x = self.layer(x, src_key_padding_mask=attention_mask == 0)
        return self.head(x[:, 0])


def main(out):
    torch.manual_seed(0)
    known = os.path.join(out, "known")
    os.makedirs(known, exist_ok=True)
    vocab = {"<s>": 0, "<pad>": 1, "</s>": 2, "<unk>": 3}
    for ch in bytes_to_unicode().values():
        vocab[ch] = len(vocab)
    merges = []
    for word in ["\u0120jump", "\u0120walk", "\u0120wave", "\u0120is", "\u0120example", "This"]:
        piece = word[0]
        for ch in word[1:]:
            merges.append(piece + " " + ch)
            piece += ch
            vocab.setdefault(piece, len(vocab))
    with open(os.path.join(known, "vocab.json"), "w") as f:
        json.dump(vocab, f, ensure_ascii=False)
    with open(os.path.join(known, "merges.txt"), "w") as f:
        f.write("#version: 0.2\n" + "\n".join(merges) + "\n")
    with open(os.path.join(known, "config.json"), "w") as f:
        json.dump({"id2label": {"0": "ENTAILMENT", "1": "NEUTRAL", "2": "CONTRADICTION"}}, f)
    model = BagOfTokens(len(vocab), {vocab["\u0120jump"]: [4.0, 0.0, 0.0], vocab["\u0120walk"]: [2.0, 0.0, 0.0]})
    example = (torch.tensor([[0, 5, 2]]), torch.tensor([[1, 1, 1]]))
    torch.jit.trace(model, example).save(os.path.join(known, "model.pt"))

    rand = os.path.join(out, "random")
    os.makedirs(rand, exist_ok=True)
    words = ["[PAD]", "[UNK]", "[CLS]", "[SEP]", "this", "example", "is", "jump", "walk", "##ing", "."]
    with open(os.path.join(rand, "vocab.txt"), "w") as f:
        f.write("\n".join(words) + "\n")
    model = TinyTransformer(len(words)).eval()
    example = (torch.tensor([[2, 7, 3, 0]]), torch.tensor([[1, 1, 1, 0]]), torch.tensor([[0, 0, 1, 0]]))
    torch.jit.trace(model, example, check_trace=False).save(os.path.join(rand, "model.pt"))


if __name__ == "__main__":
    main(sys.argv[1])
