#!/usr/bin/env bash
# The AlienGo locomotion check (about 40 minutes on 2 cores; label `locomotion`, run by
# `make test-locomotion`, not by `make test` or CI): make learning-check-aliengo must pass
# scripts/check-locomotion.py (accuracy >= 95 %, every skill >= 85 % on its row, falls < 5 %,
# root rates within 25 % of the references). Skips when ../shared/data is absent.
set -u
src=$1
build=$2
source "$(dirname "$0")/common.sh" make
cd "$src" || exit 1
if [ ! -d ../shared/data/reference/amp_for_hardware_aliengo ]; then
  echo "skipped: ../shared/data/reference/amp_for_hardware_aliengo is absent"
  exit 0
fi
make --no-print-directory BUILD="$build" OUT="$tmp/out" learning-check-aliengo > "$tmp/make.log" 2>&1
status=$?
grep -A12 "^accuracy" "$tmp/make.log"
[ "$status" -eq 0 ] || { tail -20 "$tmp/make.log"; fail "make learning-check-aliengo (exit $status)"; }
[ -s "$tmp/out/check_aliengo/curves.png" ] && [ -s "$tmp/out/check_aliengo/skills.mp4" ] &&
  [ -s "$tmp/out/check_aliengo/csi/rollout.mp4" ] || fail "the check did not write its curves and videos"
finish
