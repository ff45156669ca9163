#!/usr/bin/env bash
# csi-render: success on a motion and on mocap, and documented failures (exit code, no output).
set -u
tool=$1
src=$2
retarget=$3
source "$(dirname "$0")/common.sh" csi-render
"$retarget" "$src/data/mocap/demo/wave.bvh" --robot "$src/data/robots/h1/h1.yaml" \
  --map "$src/data/maps/cmu_cgspeed_bvh_h1.yaml" -o "$tmp/wave.npz" --end 1 --log_level quiet >/dev/null || fail "retarget"
run 0 "motion to video and sheet" - -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml" -o "$tmp/wave.mp4" --sheet "$tmp/wave.png" --size 320x240
[ -s "$tmp/wave.mp4" ] && [ -s "$tmp/wave.png" ] || fail "no video or sheet"
run 0 "mocap next to the robot" - -- "$tool" "$src/data/mocap/demo/wave.bvh" --map "$src/data/maps/cmu_cgspeed_bvh_h1.yaml" \
  --compare "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml" --sheet "$tmp/side.png" --size 160x120 --end 1
run 2 "nothing to write" "$tmp/out.mp4" -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml"
run 2 "bad size" "$tmp/out.mp4" -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml" -o "$tmp/out.mp4" --size 12
run 2 "--play beside --trajectory" "$tmp/out.mp4" -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml" -o "$tmp/out.mp4" --play each_skill --trajectory 0
run 2 "wrong video extension" "$tmp/out.mp4" -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/h1/h1.yaml" -o "$tmp/out.avi"
run 3 "missing input" "$tmp/out.mp4" -- "$tool" "$tmp/none.npz" -o "$tmp/out.mp4"
echo "garbage" > "$tmp/bad.npz"
run 4 "corrupt input" "$tmp/out.mp4" -- "$tool" "$tmp/bad.npz" -o "$tmp/out.mp4"
rm -f "$tmp/bad.npz"
run 4 "motion of another robot" "$tmp/out.mp4" -- "$tool" "$tmp/wave.npz" --robot "$src/data/robots/bruce/bruce.yaml" -o "$tmp/out.mp4"
finish
