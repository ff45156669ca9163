#!/usr/bin/env bash
# csi-rollout, csi-match, csi-apd: the evaluation chain on a tiny trained policy, and failures.
set -u
bin=$1
src=$2
source "$(dirname "$0")/common.sh" csi-rollout
cd "$src" || exit 1
"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 1 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 32 --discriminator_updates 1 --log_level quiet >/dev/null || fail "csi-train"
ck="$tmp/run/checkpoint_1.pt"
run 0 "rollout, random labels" - -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/random.npz" --num_trajectories 12 --steps 20
run 0 "rollout, label switches" - -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/switch.npz" --num_trajectories 12 --steps 20 --schedule switch
run 2 "bad schedule" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$ck" -o "$tmp/out.npz" --schedule sometimes
run 2 "label out of range" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/out.npz" --schedule list --labels 9
run 3 "missing checkpoint" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$tmp/none.pt" -o "$tmp/out.npz"

tool_name=csi-match
run 0 "match" - -- "$bin/csi-match" --trajectories "$tmp/switch.npz" --dataset "$tmp/demo.npz" -o "$tmp/m.json" --plots "$tmp/m"
for f in m.json m_coverage.png m_confusion.png m_transitions.png; do [ -s "$tmp/$f" ] || fail "match did not write $f"; done
grep -q '"transitions"' "$tmp/m.json" || fail "no transition matrix for a switch schedule"
"$bin/csi-label" data/skills/demo_h1.yaml -o "$tmp/h1.npz" --log_level quiet >/dev/null || fail "csi-label h1"
run 4 "dataset of another robot" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/random.npz" --dataset "$tmp/h1.npz" -o "$tmp/out.json"
: > "$tmp/empty.npz"
run 4 "empty trajectories file" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/empty.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json"
run 4 "a dataset given as trajectories" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/demo.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json"

tool_name=csi-apd
run 0 "apd" - -- "$bin/csi-apd" --trajectories "$tmp/random.npz" -o "$tmp/a.json" --sample_size 6
grep -q '"apd_mean"' "$tmp/a.json" || fail "no APD in the output"
run 4 "apd of an empty file" "$tmp/out.json" -- "$bin/csi-apd" --trajectories "$tmp/empty.npz" -o "$tmp/out.json"
run 2 "apd with a bad output name" - -- "$bin/csi-apd" --trajectories "$tmp/random.npz" -o "$tmp/a.txt"
finish
