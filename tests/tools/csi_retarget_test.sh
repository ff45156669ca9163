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
run 2 "mocap without a map" "$tmp/a.npz" -- "$tool" "$walk" --robot "$robot" -o "$tmp/a.npz"

echo "existing" > "$tmp/keep.npz"
"$tool" "$tmp/truncated.bvh" --robot "$robot" --map "$map" -o "$tmp/keep.npz" 2>/dev/null
[ "$(cat "$tmp/keep.npz")" = "existing" ] || fail "a failed run overwrote an existing output"

finish
