#!/usr/bin/env bash
# A locomotion learning check at full scale (labels locomotion and shared-data; make
# test-locomotion runs the AlienGo one, about 55 minutes on 2 cores; the humanoid one takes
# about 1 h 40 min): make learning-check-NAME trains data/train/check_NAME.yaml, rolls out the
# checkpoint the run measured best (60 x 200, uniform labels), matches the rollouts and enforces
# csi-check's criteria (commanded-skill accuracy, every skill's own row, falls,
# root rates against the references; docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md). Skips when the check's data is absent.
# usage: locomotion_check_test.sh SRC BUILD NAME SHARED_SUBDIR
set -u
src=$1
build=$2
name=$3
needs=$4
source "$(dirname "$0")/common.sh" make
cd "$src" || exit 1
shared=$(cd .. && pwd)/shared/data
if [ ! -d "$shared/$needs" ]; then
  echo "skipped: $shared/$needs is absent"
  exit 0
fi
make --no-print-directory BUILD="$build" OUT="$tmp/out" SHARED_DATA="$shared" "learning-check-$name-artifacts" > "$tmp/make.log" 2>&1 ||
  { tail -30 "$tmp/make.log"; fail "make learning-check-$name-artifacts (csi-check --enforce: a criterion failed)"; }
summary=$tmp/out/check_$name/summary.json
if [ -s "$summary" ]; then
  /usr/bin/python3 - "$summary" <<'PY' || fail "learning-check-$name: the summary does not pass"
import json, sys
s = json.load(open(sys.argv[1]))
print(json.dumps({k: v for k, v in s.items() if k != "skills"}, indent=1))
for skill in s.get("skills", []):
    print(" ", json.dumps(skill))
sys.exit(0 if s.get("passed") else 1)
PY
else
  fail "learning-check-$name: no summary.json"
fi
finish
