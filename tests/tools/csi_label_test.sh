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
# Values, not bytes: a null label, a negative or empty frame crop, a NaN map unit are refused by line.
# Also a caption without a word and a repeated key (whose second value would be ignored).
for damage in "s/label: Walk Forward/label: null/" "s/start: 1.0,/start_frame: -3,/" "s/start: 1.0,/start_frame: 10, end_frame: 5,/" \
    "s/captions: \[walk forward\]/captions: 5/" "s/captions: \[stand still\]/captions: [.nan]/" \
    "s/label: Marching,/label: Marching, label: March,/"; do
  sed "$damage" "$src/data/skills/demo_bruce.yaml" | sed "s|\.\./|$src/data/|g" > "$tmp/bad.yaml"
  run 4 "manifest: $damage" "$tmp/out.npz" -- "$tool" "$tmp/bad.yaml" -o "$tmp/out.npz"
done
sed 's/^  skeleton: cmu_cgspeed_bvh$/&\n  units_m: .nan/' "$src/data/maps/cmu_cgspeed_bvh_bruce.yaml" > "$tmp/nan_map.yaml"
grep -q "units_m: .nan" "$tmp/nan_map.yaml" || fail "the map damage did not apply"
sed "s|\.\./maps/cmu_cgspeed_bvh_bruce.yaml|$tmp/nan_map.yaml|; s|\.\./|$src/data/|g" "$src/data/skills/demo_bruce.yaml" > "$tmp/nan.yaml"
run 4 "map units_m: .nan" "$tmp/out.npz" -- "$tool" "$tmp/nan.yaml" -o "$tmp/out.npz"
grep -q "units_m nan" "$tmp/stderr" || fail "units_m .nan: the error does not name it: $(cat "$tmp/stderr")"
finish
