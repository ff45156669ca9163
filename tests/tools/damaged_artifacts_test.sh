#!/usr/bin/env bash
# Damaged artifacts whose layout is right but whose values are not (clip indices outside the
# frames, labels outside the label table, NaN states, empty tables): every tool that reads one
# must refuse it with exit 4 and the offending value named, write nothing, and not crash.
# These are the files a mutation probe found crashing csi-match, csi-render and csi-train
# after `csi-inspect --validate` had passed them.
set -u
bin=$1
src=$2
python=$3
source "$(dirname "$0")/common.sh" csi-inspect
cd "$src" || exit 1
damage() { "$python" "$src/tests/tools/damage_npz.py" "$@" || fail "damage_npz.py $*"; }
# damaged WHAT MESSAGE GOOD EDIT: writes $tmp/bad.npz from GOOD with EDIT; docs/errors.md's table lists
# WHAT; csi-inspect --validate refuses it saying MESSAGE.
damaged() {
  local what=$1 message=$2 good=$3 edit=$4
  grep -qF "| $what |" docs/errors.md || fail "docs/errors.md's table of damaged input lacks '$what'"
  damage "$good" "$tmp/bad.npz" "$edit"
  tool_name=csi-inspect
  run 4 "$what: --validate" - -- "$bin/csi-inspect" --validate "$tmp/bad.npz"
  grep -qF -- "$message" "$tmp/stderr" "$tmp/stdout" || fail "$what: --validate does not say '$message'"
}

"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 1 --num_envs 4 --horizon 4 --minibatch_size 16 \
  --discriminator_batch 16 --discriminator_updates 1 --checkpoint_every 1 --log_level quiet >/dev/null || fail "csi-train"
ck="$tmp/run/checkpoint_1.pt"
"$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/rollout.npz" --num_trajectories 2 --steps 5 \
  --log_level quiet >/dev/null || fail "csi-rollout"
frames=$("$python" -c "import numpy as np; print(len(np.load('$tmp/demo.npz')['root_pos']))")
nq=$("$python" -c "import numpy as np; print(np.load('$tmp/demo.npz')['joint_pos'].shape[1])")
half=$("$python" -c "import numpy as np; print(np.load('$tmp/rollout.npz')['states'].size // 2)")

# name | the message's part | edits of the demo dataset
datasets=(
  "negative clip_start|clip_start -4 is outside|clip_start[0]=-4"
  "clip beyond the frames|clip_length $((frames + 5)) from frame 0|clip_length[0]=$((frames + 5))"
  "clip_label out of range|clip_label 9 is outside|clip_label[0]=9"
  "no labels|meta labels is []|meta.labels=[]"
  "no clips in meta|meta clips is []|meta.clips=[]"
  "NaN joint position|field 'joint_pos' holds nan at [3, 0]|joint_pos[$((3 * nq))]=nan"
  "fps 0|meta fps is 0|meta.fps=0"
  "fps null|meta fps is null|meta.fps=null"
)
for entry in "${datasets[@]}"; do
  IFS='|' read -r what message edit <<<"$entry"
  damaged "$what" "$message" "$tmp/demo.npz" "$edit"
  tool_name=csi-train
  run 4 "$what: csi-train" "$tmp/run_bad" -- "$bin/csi-train" --dataset "$tmp/bad.npz" -o "$tmp/run_bad" --iterations 1 \
    --num_envs 4 --horizon 4 --minibatch_size 16 --discriminator_batch 16
  grep -qF -- "$message" "$tmp/stderr" || fail "$what: csi-train does not say '$message': $(cat "$tmp/stderr")"
  tool_name=csi-match
  run 4 "$what: csi-match" "$tmp/m.json" -- "$bin/csi-match" --trajectories "$tmp/rollout.npz" --dataset "$tmp/bad.npz" \
    -o "$tmp/m.json"
  tool_name=csi-render
  run 4 "$what: csi-render" "$tmp/v.png" -- "$bin/csi-render" "$tmp/bad.npz" --robot data/robots/bruce/bruce.yaml \
    --sheet "$tmp/v.png" --size 64x64
  tool_name=csi-rollout
  run 4 "$what: csi-rollout" "$tmp/r.npz" -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/bad.npz" \
    -o "$tmp/r.npz" --num_trajectories 1 --steps 2
done

trajectories=(
  "NaN state|field 'states' holds nan at [1, 0, 0]|states[$half]=nan"
  "label out of range|field 'labels' holds 7 at trajectory 0, step 2|labels[2]=7"
  "no label names|meta label_names is empty|meta.label_names=[]"
)
for entry in "${trajectories[@]}"; do
  IFS='|' read -r what message edit <<<"$entry"
  damaged "$what" "$message" "$tmp/rollout.npz" "$edit"
  tool_name=csi-match
  run 4 "$what: csi-match" "$tmp/m.json" -- "$bin/csi-match" --trajectories "$tmp/bad.npz" --dataset "$tmp/demo.npz" \
    -o "$tmp/m.json"
  grep -qF -- "$message" "$tmp/stderr" || fail "$what: csi-match does not say '$message': $(cat "$tmp/stderr")"
  tool_name=csi-apd
  run 4 "$what: csi-apd" "$tmp/a.json" -- "$bin/csi-apd" --trajectories "$tmp/bad.npz" -o "$tmp/a.json" --sample_size 2
done
finish
