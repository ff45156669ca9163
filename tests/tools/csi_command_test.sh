#!/usr/bin/env bash
# csi-command: text -> ranked skills, a scripted two-command rollout whose label switches at
# the commanded step, interactive commands from stdin, rendering with the command overlay,
# and the documented failures.
set -u
bin=$1
src=$2
py=$3
source "$(dirname "$0")/common.sh" csi-command
cd "$src" || exit 1
tool="$bin/csi-command"
"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 1 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 32 --discriminator_updates 1 --log_level quiet >/dev/null || fail "csi-train"
ck="$tmp/run/checkpoint_1.pt"

run 0 "text to ranked skills" - -- "$tool" --dataset "$tmp/demo.npz" --text "show me how you march on the spot"
grep -q '"best": "Marching"' "$tmp/stdout" || fail "march command did not rank Marching first: $(head -c 300 "$tmp/stdout")"
run 0 "text with the checkpoint's dataset" - -- "$tool" --checkpoint "$ck" --text "stand still"
grep -q '"best": "Stand Still"' "$tmp/stdout" || fail "stand command did not rank Stand Still first"

# --text with WordNet loads no libtorch: the policy and the NLI backend are a module loaded on
# demand (lib/command/torch_module.h). A copy of the tool without its module still answers
# --text, and a rollout then fails naming the module, writing nothing.
if ldd "$tool" | grep -q torch; then fail "csi-command links libtorch: $(ldd "$tool" | grep torch | head -1)"; fi
mkdir -p "$tmp/alone/bin" && cp "$tool" "$tmp/alone/bin/"
run 0 "text without the libtorch module" - -- "$tmp/alone/bin/csi-command" --checkpoint "$ck" --text "stand still"
grep -q '"best": "Stand Still"' "$tmp/stdout" || fail "the tool without its module did not rank Stand Still first"
run 1 "rollout without the libtorch module" "$tmp/out.npz" -- "$tmp/alone/bin/csi-command" --checkpoint "$ck" --script <(printf "0\tstand still\n") -o "$tmp/out.npz"
grep -q "libcsi_command_torch.so' is missing" "$tmp/stderr" || fail "no message naming the missing module: $(head -c 300 "$tmp/stderr")"

# Two commands: Stand Still from 0 s, Marching from 2 s = step 100 at 50 Hz; 4 s more after it.
printf '# demo script\n0\tstand still\n2.0\tnow march in place lifting your knees\n' > "$tmp/cmds.txt"
run 0 "scripted rollout" - -- "$tool" --checkpoint "$ck" --script "$tmp/cmds.txt" -o "$tmp/cmd.npz"
"$py" - "$tmp/cmd.npz" <<'PY' || fail "scripted rollout: labels do not switch at step 100"
import json, sys, zipfile
import numpy as np
z = np.load(sys.argv[1])
labels = z["labels"]
meta = json.loads(zipfile.ZipFile(sys.argv[1]).read("meta.json"))
names = meta["label_names"]
stand, march = names.index("Stand Still"), names.index("Marching")
assert labels.shape == (1, 300), labels.shape
assert (labels[0, :100] == stand).all() and (labels[0, 100:] == march).all(), labels[0, 95:105]
assert [c["step"] for c in meta["commands"]] == [0, 100], meta["commands"]
assert meta["commands"][1]["text"].startswith("now march"), meta["commands"]
PY
run 0 "render the commanded rollout" - -- "$bin/csi-render" "$tmp/cmd.npz" -o "$tmp/cmd.mp4" --size 160x120
[ -s "$tmp/cmd.mp4" ] || fail "no video of the commanded rollout"

printf 'walk forward\nturn left in place\n' > "$tmp/typed.txt"
run 0 "interactive commands" - -- "$tool" --checkpoint "$ck" --interactive --hold 0.5 -o "$tmp/int.npz" < "$tmp/typed.txt"
[ "$(grep -c '"step"' "$tmp/stdout")" -eq 2 ] || fail "interactive: not one JSON line per command"
grep -q '"name":"Turn Left in Place","step":25' "$tmp/stdout" || fail "interactive: second command not at step 25: $(cat "$tmp/stdout")"
"$py" -c "import numpy as np, sys; assert np.load(sys.argv[1])['labels'].shape == (1, 50)" "$tmp/int.npz" || fail "interactive: not 2 x 0.5 s of steps"

run 2 "no mode" - -- "$tool" --dataset "$tmp/demo.npz"
run 2 "two modes" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --interactive
run 2 "script without a checkpoint" "$tmp/out.npz" -- "$tool" --dataset "$tmp/demo.npz" --script "$tmp/cmds.txt" -o "$tmp/out.npz"
run 2 "unknown backend" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --backend gpt
run 2 "nli without a model" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --backend nli
run 3 "missing nli model" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --backend nli --model "$tmp/none"
run 2 "unknown fallback skill" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --fallback Backflip
run 3 "missing WordNet" - -- "$tool" --dataset "$tmp/demo.npz" --text "walk" --wordnet "$tmp/none"
run 3 "missing script" "$tmp/out.npz" -- "$tool" --checkpoint "$ck" --script "$tmp/none.txt" -o "$tmp/out.npz"
printf 'soon\tjump\n' > "$tmp/bad.txt"
run 4 "malformed script line" "$tmp/out.npz" -- "$tool" --checkpoint "$ck" --script "$tmp/bad.txt" -o "$tmp/out.npz"
printf '2\twalk forward\n1\tstand still\n' > "$tmp/order.txt"
run 4 "commands out of time order" "$tmp/out.npz" -- "$tool" --checkpoint "$ck" --script "$tmp/order.txt" -o "$tmp/out.npz"
printf '0\twalk forward\n1e300\tstand still\n' > "$tmp/far.txt"
run 4 "a command time past a day" "$tmp/out.npz" -- "$tool" --checkpoint "$ck" --script "$tmp/far.txt" -o "$tmp/out.npz"
grep -q "time 1e300 s is past the longest script" "$tmp/stderr" || fail "a command time past a day: no clear message"
run 3 "missing checkpoint" "$tmp/out.npz" -- "$tool" --checkpoint "$tmp/none.pt" --script "$tmp/cmds.txt" -o "$tmp/out.npz"
"$bin/csi-label" data/skills/demo_h1.yaml -o "$tmp/h1.npz" --log_level quiet >/dev/null || fail "csi-label h1"
run 4 "dataset with other skills than the policy" "$tmp/out.npz" -- "$tool" --checkpoint "$ck" --dataset "$tmp/h1.npz" --script "$tmp/cmds.txt" -o "$tmp/out.npz"
: > "$tmp/empty.npz"
run 4 "empty dataset file" - -- "$tool" --dataset "$tmp/empty.npz" --text "walk"
finish
