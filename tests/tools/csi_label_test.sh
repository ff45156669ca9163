#!/usr/bin/env bash
# csi-label: success on the demo manifest, and documented failures (exit code, no output).
set -u
tool=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() {  # run CODE DESCRIPTION -- command...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  if [ "$got" -ne "$want" ]; then fail "$what: exit $got, expected $want"; cat "$tmp/stderr"; else echo "ok: $what (exit $got)"; fi
  if [ "$want" -ne 0 ]; then
    [ -e "$tmp/out.npz" ] && fail "$what: left an output file"
    grep -q "^csi-label: error: " "$tmp/stderr" || fail "$what: no one-line error"
  fi
}
run 0 "demo manifest" -- "$tool" "$src/data/skills/demo_bruce.yaml" -o "$tmp/demo.npz"
[ -s "$tmp/demo.npz" ] || fail "no dataset written"
run 2 "no output given" -- "$tool" "$src/data/skills/demo_bruce.yaml"
run 3 "missing manifest" -- "$tool" "$tmp/none.yaml" -o "$tmp/out.npz"
printf 'robot: %s\nclips: []\n' "$src/data/robots/h1/h1.yaml" > "$tmp/empty.yaml"
run 4 "empty manifest" -- "$tool" "$tmp/empty.yaml" -o "$tmp/out.npz"
run 3 "paper manifest without its data" -- "$tool" "$src/data/skills/h_interaction.yaml" -o "$tmp/out.npz" --data_dir "$tmp/nothing"
grep -q "make data" "$tmp/stderr" || fail "the hint does not say where the data comes from"
echo "$failures failure(s)"
[ "$failures" -eq 0 ]
