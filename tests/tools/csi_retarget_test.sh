#!/usr/bin/env bash
# csi-retarget: success on a demo clip, and each documented failure: exit code, one-line error,
# and no output file left behind.
set -u
tool=$1
src=$2
source "$(dirname "$0")/common.sh" csi-retarget

robot="$src/data/robots/h1/h1.yaml"
map="$src/data/maps/cmu_cgspeed_bvh_h1.yaml"
walk="$src/data/mocap/demo/walk.bvh"

run 0 "demo walk onto H1" "$tmp/walk.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/walk.npz" --end 1.5
[ -s "$tmp/walk.npz" ] || fail "no motion written"
grep -q "keypoint error mean" "$tmp/stderr" || fail "no quality report on stderr"
run 0 "help" "$tmp/none" -- "$tool" --help

run 2 "missing required options" "$tmp/a.npz" -- "$tool" "$walk" -o "$tmp/a.npz"
run 2 "bad fps" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/a.npz" --fps 0
run 2 "crop outside the clip" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/a.npz" --start 10 --end 20
run 2 "contact height 0" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/a.npz" --contact_height 0
run 2 "contact speed NaN" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/a.npz" --contact_speed nan
run 2 "crop at 1e308 s" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$map" -o "$tmp/a.npz" --start 1e308
run 3 "missing mocap" "$tmp/a.npz" -- "$tool" "$tmp/none.bvh" --robot "$robot" --map "$map" -o "$tmp/a.npz"
run 3 "missing map" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/none.yaml" -o "$tmp/a.npz"

head -c 3000 "$walk" > "$tmp/truncated.bvh"
run 4 "truncated BVH" "$tmp/a.npz" -- "$tool" "$tmp/truncated.bvh" --robot "$robot" --map "$map" -o "$tmp/a.npz"
sed 's/^ROOT Hips/ROOT/' "$walk" > "$tmp/malformed.bvh"
run 4 "malformed BVH" "$tmp/a.npz" -- "$tool" "$tmp/malformed.bvh" --robot "$robot" --map "$map" -o "$tmp/a.npz"

printf ':units\n  length 0.45\n  angle deg\n:bonedata\n  begin\n     name lfemur\n     direction 0 -1 0\n' > "$tmp/01.asf"
printf '1\nroot 0 0 0 0 0 0\n' > "$tmp/01_01.amc"
run 4 "truncated ASF" "$tmp/a.npz" -- "$tool" "$tmp/01_01.amc" --robot "$robot" --map "$src/data/maps/cmu_asf_h1.yaml" -o "$tmp/a.npz"
if [ -f "$src/../shared/data/mocap/cmu/asf_amc/02.asf" ]; then
  cp "$src/../shared/data/mocap/cmu/asf_amc/02.asf" "$tmp/02.asf"
  printf '1\nroot 0 0 0 0 0 0\nlfemur 1 2\n' > "$tmp/02_01.amc"
  run 4 "AMC with a wrong value count" "$tmp/a.npz" -- "$tool" "$tmp/02_01.amc" --robot "$robot" --map "$src/data/maps/cmu_asf_h1.yaml" -o "$tmp/a.npz"
fi

sed 's/source: LeftToe,/source: LeftToeTip,/' "$map" > "$tmp/missing_joint.yaml"
run 4 "map naming a missing joint" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/missing_joint.yaml" -o "$tmp/a.npz"
grep -q "LeftToeTip" "$tmp/stderr" || fail "the error does not name the missing joint"
run 4 "robot without the mapped links" "$tmp/a.npz" -- "$tool" "$walk" --robot "$src/data/robots/bruce/bruce.yaml" --map "$map" -o "$tmp/a.npz"
sed 's/robot: h1/robot: bruce/' "$map" > "$tmp/h1_links_on_bruce.yaml"
run 4 "map links missing from the robot" "$tmp/a.npz" -- "$tool" "$walk" --robot "$src/data/robots/bruce/bruce.yaml" --map "$tmp/h1_links_on_bruce.yaml" -o "$tmp/a.npz"
grep -q "lacks" "$tmp/stderr" || fail "the error does not say which link the robot lacks"

# Importing another framework's motion (JSON, any extension) needs no map.
"$tool" "$walk" --robot "$src/data/robots/bruce/bruce.yaml" --map "$src/data/maps/cmu_cgspeed_bvh_bruce.yaml" \
  -o "$tmp/bruce.npz" --end 1 --motion_imitation_json "$tmp/bruce_mi.txt" >/dev/null 2>&1 || fail "bruce export"
run 0 "import a motion_imitation motion" "$tmp/imported.npz" -- "$tool" "$tmp/bruce_mi.txt" --robot "$src/data/robots/bruce/bruce.yaml" -o "$tmp/imported.npz"
[ -s "$tmp/imported.npz" ] || fail "no imported motion written"
run 4 "import onto a robot with more joints" "$tmp/a.npz" -- "$tool" "$tmp/bruce_mi.txt" --robot "$robot" -o "$tmp/a.npz"

# --map auto (the default): the shipped map of the robot whose joints the clip has.
run 0 "mocap without a map: auto" "$tmp/auto.npz" -- "$tool" "$walk" --robot "$robot" -o "$tmp/auto.npz" --end 1.5
grep -q "skeleton family cmu_cgspeed_bvh" "$tmp/stderr" || fail "auto did not name the detected family"
python3 -c "import zipfile,json,sys; m=json.loads(zipfile.ZipFile(sys.argv[1]).read('meta.json')); assert m['skeleton_family']=='cmu_cgspeed_bvh' and m['quality_warnings']==[] and len(m['quality']['gates'])==5, m" "$tmp/auto.npz" || fail "meta.json lacks the family or the gates"
sed -E 's/\b(Left|Right)Hip\b/\1Thigh/g' "$walk" > "$tmp/unknown.bvh"
run 0 "a skeleton no shipped map fits: inferred" - -- "$tool" "$tmp/unknown.bvh" --robot "$robot" -o "$tmp/thigh.npz" --end 1.5

# Quality gates: a wrong map moves the targets, so the keypoint error stays small; each gate
# must fail (exit 4, named), and --accept_quality_warnings writes the motion marked.
sed 's/  skeleton: cmu_cgspeed_bvh/  skeleton: cmu_cgspeed_bvh\n  up_axis: "+z"\n  forward_axis: "+x"/' "$map" > "$tmp/wrong_axis.yaml"
run 4 "a map with the wrong up axis" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/wrong_axis.yaml" -o "$tmp/a.npz" --end 1.5
grep -q "root_tilt" "$tmp/stderr" || fail "the wrong axis did not fail the root_tilt gate"
grep -q "says up_axis +z but" "$tmp/stderr" || fail "no warning that the data stand along another axis"
sed 's/  left: \[\[LeftHip, RightHip\]\]/  left: [[RightHip, LeftHip]]/' "$map" > "$tmp/swapped.yaml"
run 4 "a map with left and right swapped" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/swapped.yaml" -o "$tmp/a.npz" --end 1.5
grep -q "gate failed.*mirror" "$tmp/stderr" || fail "swapped sides did not fail the mirror gate"
sed -e 's/  skeleton: cmu_cgspeed_bvh/  skeleton: cmu_cgspeed_bvh\n  units_m: 0.56444/' -e '/^scale:/,/^  robot:/c scale: 1.0' "$map" > "$tmp/wrong_units.yaml"
run 4 "a fixed-scale map with units 10x off" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/wrong_units.yaml" -o "$tmp/a.npz" --end 1.5
grep -q "gate failed.*height" "$tmp/stderr" || fail "wrong units did not fail the height gate"
run 0 "a failed gate accepted" "$tmp/marked.npz" -- "$tool" "$walk" --robot "$robot" --map "$tmp/swapped.yaml" -o "$tmp/marked.npz" --end 1.5 --accept_quality_warnings
python3 -c "import zipfile,json,sys; m=json.loads(zipfile.ZipFile(sys.argv[1]).read('meta.json')); assert 'mirror' in m['quality_warnings'], m['quality_warnings']" "$tmp/marked.npz" || fail "the accepted motion is not marked"

echo "existing" > "$tmp/keep.npz"
"$tool" "$tmp/truncated.bvh" --robot "$robot" --map "$map" -o "$tmp/keep.npz" 2>/dev/null
[ "$(cat "$tmp/keep.npz")" = "existing" ] || fail "a failed run overwrote an existing output"

# A skeleton no shipped family names (Left* renamed *_l): --map auto infers its map, records it
# in meta.json, --write_map writes it for review, and that file passed back with --map gives the
# same motion bit for bit.
sed 's/Left\([A-Za-z]*\)/\1_l/g; s/Right\([A-Za-z]*\)/\1_r/g' "$walk" > "$tmp/renamed.bvh"
run 0 "an unknown naming, map inferred" - -- "$tool" "$tmp/renamed.bvh" --robot "$robot" -o "$tmp/inferred.npz" --end 1.5 \
  --write_map "$tmp/inferred_map.yaml"
grep -q "no shipped map fits; using a map inferred" "$tmp/stderr" || fail "inference not reported"
grep -q "as LeftUpLeg: start of the two long leg segments" "$tmp/inferred_map.yaml" || fail "the written map has no evidence comments"
run 0 "the written map passed back" - -- "$tool" "$tmp/renamed.bvh" --robot "$robot" --map "$tmp/inferred_map.yaml" -o "$tmp/reread.npz" --end 1.5
/usr/bin/python3 - "$tmp/inferred.npz" "$tmp/reread.npz" <<'PY' || fail "the written map does not reproduce the motion bit for bit"
import json, sys, zipfile
import numpy as np
a, b = np.load(sys.argv[1]), np.load(sys.argv[2])
assert json.loads(zipfile.ZipFile(sys.argv[1]).read("meta.json"))["map_inferred"] is True
for name in a.files:
    if name != "meta.json":
        assert np.array_equal(a[name], b[name]), name
PY
# A hand (five alike fingers) has no legs: refused, saying so.
{ printf 'HIERARCHY\nROOT Wrist\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n'
  for f in 0 1 2 3 4; do printf ' JOINT F%sa\n {\n  OFFSET %s 0 3\n  CHANNELS 3 Zrotation Yrotation Xrotation\n  End Site\n  {\n   OFFSET 0 0 3\n  }\n }\n' $f $((f - 2)); done
  printf '}\nMOTION\nFrames: 1\nFrame Time: 0.02\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n'; } > "$tmp/hand.bvh"
run 4 "a hand has no legs" "$tmp/h.npz" -- "$tool" "$tmp/hand.bvh" --robot "$robot" --map infer -o "$tmp/h.npz"
grep -q "no two legs" "$tmp/stderr" || fail "the hand's refusal does not say what is missing: $(cat "$tmp/stderr")"
run 4 "a hand under --map auto" "$tmp/h.npz" -- "$tool" "$tmp/hand.bvh" --robot "$robot" -o "$tmp/h.npz"
grep -q "cmu_cgspeed_bvh (lacks LeftHip" "$tmp/stderr" || fail "the error does not say which joints each family lacks"
grep -q "nor could one be inferred: .*no two legs" "$tmp/stderr" || fail "the error does not say why inference failed"
# A human onto a quadruped robot: inference reads it with the robot's dog template and refuses it.
run 4 "a human under a quadruped's inference" "$tmp/q.npz" -- "$tool" "$walk" --robot "$src/data/robots/aliengo/aliengo.yaml" --map infer -o "$tmp/q.npz"
grep -q "not a quadruped" "$tmp/stderr" || fail "the quadruped refusal does not say why: $(cat "$tmp/stderr")"

finish
