#!/usr/bin/env bash
# csi-inspect: success on robots and artifacts, and every documented failure exit code.
set -u
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

expect() {  # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$tmp/err"; failures=$((failures + 1))
  else
    echo "ok: $what (exit $got)"
  fi
}

expect 0 "help" -- "$tool" --help
grep -q "validate" "$tmp/out" || { echo "FAIL: --help lacks --validate"; failures=$((failures + 1)); }
for r in h1 bruce aliengo; do
  expect 0 "validate $r yaml" -- "$tool" --validate "$src/data/robots/$r/$r.yaml"
  grep -q "^valid" "$tmp/out" || { echo "FAIL: $r not reported valid"; failures=$((failures + 1)); }
  expect 0 "inspect $r urdf" -- "$tool" "$src/data/robots/$r/$r.urdf"
done
grep -q "dof 12" "$tmp/out" || { echo "FAIL: aliengo dof not printed"; failures=$((failures + 1)); }
expect 0 "golden artifact" -- "$tool" --validate "$src/tests/formats/golden/motion_v1.npz"
grep -q "motion artifact, format_version 1" "$tmp/out" || { echo "FAIL: header not printed"; failures=$((failures + 1)); }
grep -q "joint_pos" "$tmp/out" || { echo "FAIL: arrays not printed"; failures=$((failures + 1)); }

expect 2 "no arguments" -- "$tool"
expect 2 "unknown option" -- "$tool" --frobnicate x.npz
expect 2 "unknown extension" -- "$tool" "$src/README.md"
expect 3 "missing file" -- "$tool" "$tmp/missing.npz"
grep -q "error: no such file" "$tmp/err" || { echo "FAIL: no one-line error"; failures=$((failures + 1)); }
grep -q "^hint: " "$tmp/err" || { echo "FAIL: no hint"; failures=$((failures + 1)); }
head -c 100 "$src/tests/formats/golden/motion_v1.npz" > "$tmp/truncated.npz"
expect 4 "truncated npz" -- "$tool" "$tmp/truncated.npz"
echo "not a zip at all, just text" > "$tmp/text.npz"
expect 4 "text as npz" -- "$tool" --validate "$tmp/text.npz"
printf '<robot name="x"><link name="a">' > "$tmp/broken.urdf"
expect 4 "malformed urdf" -- "$tool" "$tmp/broken.urdf"
cp "$src/data/robots/h1/h1.urdf" "$tmp/h1.urdf"
sed 's/mirror_sign: -1}/mirror_sign: 1}/g' "$src/data/robots/h1/h1.yaml" > "$tmp/h1.yaml"
expect 4 "wrong mirror signs with --validate" -- "$tool" --validate "$tmp/h1.yaml"
expect 0 "wrong mirror signs without --validate only warn" -- "$tool" "$tmp/h1.yaml"
grep -q "warning: joint" "$tmp/err" || { echo "FAIL: no mirror warning"; failures=$((failures + 1)); }

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
