#!/usr/bin/env bash
# csi-label: success on the demo manifest, and documented failures (exit code, no output).
set -u
tool=$1
src=$2
source "$(dirname "$0")/common.sh" csi-label
run 0 "demo manifest" - -- "$tool" "$src/data/skills/demo_bruce.yaml" -o "$tmp/demo.npz"
[ -s "$tmp/demo.npz" ] || fail "no dataset written"
run 2 "no output given" "$tmp/out.npz" -- "$tool" "$src/data/skills/demo_bruce.yaml"
run 3 "missing manifest" "$tmp/out.npz" -- "$tool" "$tmp/none.yaml" -o "$tmp/out.npz"
printf 'robot: %s\nclips: []\n' "$src/data/robots/h1/h1.yaml" > "$tmp/empty.yaml"
run 4 "empty manifest" "$tmp/out.npz" -- "$tool" "$tmp/empty.yaml" -o "$tmp/out.npz"
run 3 "paper manifest without its data" "$tmp/out.npz" -- "$tool" "$src/data/skills/h_interaction.yaml" -o "$tmp/out.npz" --data_dir "$tmp/nothing"
grep -q "make data" "$tmp/stderr" || fail "the hint does not say where the data comes from"
finish
