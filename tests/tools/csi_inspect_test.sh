#!/usr/bin/env bash
# csi-inspect: success on robots and artifacts, and every documented failure exit code.
set -u
tool=$1
src=$2
retarget=$3
source "$(dirname "$0")/common.sh" csi-inspect

run 0 "help" - -- "$tool" --help
grep -q "validate" "$tmp/stdout" || fail "--help lacks --validate"
for r in h1 bruce aliengo; do
  run 0 "validate $r yaml" - -- "$tool" --validate "$src/data/robots/$r/$r.yaml"
  grep -q "^valid" "$tmp/stdout" || fail "$r not reported valid"
  run 0 "inspect $r urdf" - -- "$tool" "$src/data/robots/$r/$r.urdf"
done
grep -q "dof 12" "$tmp/stdout" || fail "aliengo dof not printed"
run 0 "golden artifact" - -- "$tool" --validate "$src/tests/formats/golden/motion_v1.npz"
grep -q "motion artifact, format_version 1" "$tmp/stdout" || fail "header not printed"
grep -q "joint_pos" "$tmp/stdout" || fail "arrays not printed"

# The robot an artifact names: its joints must be the artifact's, name for name.
grep -q "is no shipped robot: its joints are not checked" "$tmp/stderr" || fail "the golden toy robot was not reported unchecked"
damage=$src/tests/tools/damage_npz.py
"$retarget" "$src/data/mocap/demo/wave.bvh" --robot "$src/data/robots/h1/h1.yaml" -o "$tmp/wave.npz" --end 1 --log_level quiet >/dev/null ||
  fail "retarget"
run 0 "an H1 motion against H1" - -- "$tool" --validate "$tmp/wave.npz"
swapped=$(/usr/bin/python3 -c "import json,sys,zipfile; n=json.loads(zipfile.ZipFile(sys.argv[1]).read('meta.json'))['joint_names']
n[0], n[1] = n[1], n[0]; print(json.dumps(n))" "$tmp/wave.npz")
/usr/bin/python3 "$damage" "$tmp/wave.npz" "$tmp/swapped.npz" "meta.joint_names=$swapped"
run 4 "joint_names that are not the robot's" - -- "$tool" --validate "$tmp/swapped.npz"
grep -q "are not robot 'h1''s actuated joints" "$tmp/stderr" || fail "the joint mismatch is not named: $(cat "$tmp/stderr")"
run 4 "an H1 motion against --robot BRUCE" - -- "$tool" --validate "$tmp/wave.npz" --robot "$src/data/robots/bruce/bruce.yaml"
run 3 "a robot yaml that does not exist" - -- "$tool" --validate "$tmp/wave.npz" --robot "$tmp/none.yaml"

run 2 "no arguments" - -- "$tool"
run 2 "unknown option" - -- "$tool" --frobnicate x.npz
run 2 "unknown extension" - -- "$tool" "$src/README.md"
run 3 "missing file" - -- "$tool" "$tmp/missing.npz"
grep -q "error: no such file" "$tmp/stderr" || fail "no one-line error"
# A path that is not valid UTF-8 is still a path: exit 3 with our message, not a raw JSON error.
run 3 "a missing file whose name is not UTF-8" - -- "$tool" "$tmp/"$'\xff\xfe'".npz"
grep -q "json.exception" "$tmp/stderr" && fail "a non-UTF-8 path gave a raw library message: $(cat "$tmp/stderr")"
ln -s /dev/zero "$tmp/zero.urdf"
run 3 "/dev/zero as a robot" - -- "$tool" --validate "$tmp/zero.urdf"
grep -q "^hint: " "$tmp/stderr" || fail "no hint"
head -c 100 "$src/tests/formats/golden/motion_v1.npz" > "$tmp/truncated.npz"
run 4 "truncated npz" - -- "$tool" "$tmp/truncated.npz"
echo "not a zip at all, just text" > "$tmp/text.npz"
run 4 "text as npz" - -- "$tool" --validate "$tmp/text.npz"
printf '<robot name="x"><link name="a">' > "$tmp/broken.urdf"
run 4 "malformed urdf" - -- "$tool" "$tmp/broken.urdf"
cp "$src/data/robots/h1/h1.urdf" "$tmp/h1.urdf"
sed 's/mirror_sign: -1}/mirror_sign: 1}/g' "$src/data/robots/h1/h1.yaml" > "$tmp/h1.yaml"
run 4 "wrong mirror signs with --validate" - -- "$tool" --validate "$tmp/h1.yaml"
run 0 "wrong mirror signs without --validate only warn" - -- "$tool" "$tmp/h1.yaml"
grep -q "warning: joint" "$tmp/stderr" || fail "no mirror warning"

finish
